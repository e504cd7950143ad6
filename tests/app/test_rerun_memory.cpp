// When the workbench lets go of the data its detections keep for fast re-runs
// (app/jobs/rerun_memory.h), on a machine whose free memory the test sets.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <numeric>
#include <optional>
#include <vector>

#include "app/jobs/rerun_memory.h"
#include "edges/compact_indices.h"
#include "edges/edge_pipeline.h"
#include "edges/edge_types.h"

namespace seamline::app {
namespace {

// A result holding `points` kept indices as its re-run data (no grid).
edges::EdgeResult resultHolding(std::size_t points) {
  std::vector<std::uint32_t> kept(points);
  std::iota(kept.begin(), kept.end(), 0u);
  edges::EdgeResult r;
  r.rerun = std::make_shared<edges::RerunData>();
  r.rerun->kept = std::make_shared<const edges::CompactIndices>(edges::CompactIndices::fromValues(kept));
  return r;
}

struct Machine {
  std::uint64_t available = 0;
  RerunMemory memory;
  Machine() {
    memory.setProbe([this] { return std::optional<std::uint64_t>(available); });
  }
};

TEST(RerunMemory, KeepsWhileTwiceTheDataIsLeft) {
  Machine m;
  const edges::EdgeResult r = resultHolding(100000);
  const std::uint64_t data = edges::rerunDataBytes(r);
  ASSERT_GT(data, 100000u);
  m.available = 2 * data;
  EXPECT_FALSE(m.memory.landed(r));
  EXPECT_TRUE(r.rerun->kept);
  EXPECT_FALSE(m.memory.memoryIsShort());
}

TEST(RerunMemory, DropsEveryResultsDataWhenShort) {
  Machine m;
  const edges::EdgeResult older = resultHolding(100000);
  const edges::EdgeResult r = resultHolding(100000);
  const std::uint64_t data = edges::rerunDataBytes(r);
  m.available = 10 * data;
  ASSERT_FALSE(m.memory.landed(older));
  m.available = 2 * data - 1;
  const auto dropped = m.memory.landed(r);
  ASSERT_TRUE(dropped);
  EXPECT_EQ(dropped->bytes, 2 * data);  // the undo history's too
  EXPECT_EQ(dropped->available, 2 * data - 1);
  EXPECT_EQ(dropped->needed, 2 * data);
  EXPECT_FALSE(dropped->still_short);
  EXPECT_FALSE(r.rerun->kept);
  EXPECT_FALSE(older.rerun->kept);
  EXPECT_TRUE(m.memory.memoryIsShort());
}

// Between two and four times the data, a run after a drop drops again (the
// threshold's margin); four times ends the short spell and the bound is two
// times again.
TEST(RerunMemory, KeepsAgainOnlyWithAMargin) {
  Machine m;
  const std::uint64_t data = edges::rerunDataBytes(resultHolding(100000));
  m.available = data;
  ASSERT_TRUE(m.memory.landed(resultHolding(100000)));

  m.available = 3 * data;  // enough before the drop, not after
  const edges::EdgeResult second = resultHolding(100000);
  const auto again = m.memory.landed(second);
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->still_short);
  EXPECT_EQ(again->needed, 4 * data);
  EXPECT_FALSE(second.rerun->kept);

  m.available = 4 * data;
  const edges::EdgeResult third = resultHolding(100000);
  EXPECT_FALSE(m.memory.landed(third));
  EXPECT_TRUE(third.rerun->kept);
  EXPECT_FALSE(m.memory.memoryIsShort());

  m.available = 3 * data;  // the bound is two times again
  const edges::EdgeResult fourth = resultHolding(100000);
  EXPECT_FALSE(m.memory.landed(fourth));
  EXPECT_TRUE(fourth.rerun->kept && third.rerun->kept);
}

TEST(RerunMemory, UnknownMemoryDropsNothing) {
  RerunMemory memory;
  memory.setProbe([] { return std::optional<std::uint64_t>(); });
  const edges::EdgeResult r = resultHolding(1000);
  EXPECT_FALSE(memory.landed(r));
  EXPECT_TRUE(r.rerun->kept);
}

}  // namespace
}  // namespace seamline::app
