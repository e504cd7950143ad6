// Re-running the colour-seam pipeline from a stage equals a full run with the
// new parameters, for every seam key; a failed re-run changes nothing.
#include <gtest/gtest.h>

#include "core/config_params.h"
#include "core/errors.h"
#include "seam/seam_pipeline.h"
#include "sim/simulator.h"
#include "support/param_perturb.h"

namespace seamline {
namespace {

// A green-marked scene seen by a D435 from 0.3 m, 70 deg above.
PointCloud greenMarked(const std::string& scene) {
  SimParams sp;
  sp.sensor = SensorKind::D435;
  sp.distance = 0.3;
  sp.elevation_deg = 70;
  sp.seed = 3;
  sp.marker = MarkerColour::Green;
  return sim::simulate(scene, sp).cloud;
}

const PointCloud& markedCloud() {
  static const PointCloud cloud = greenMarked("usweep");
  return cloud;
}

// The straight butt: its gap splits the marker's stroke into two blobs, which
// only the blob keys join or drop.
const PointCloud& buttCloud() {
  static const PointCloud cloud = greenMarked("butt");
  return cloud;
}

void expectSameResult(const seam::SeamResult& a, const seam::SeamResult& b) {
  EXPECT_EQ(a.mask, b.mask);
  EXPECT_EQ(a.blob, b.blob);
  EXPECT_EQ(a.ordered.backbone, b.ordered.backbone);
  EXPECT_EQ(a.spline.control, b.spline.control);
  EXPECT_EQ(a.counts, b.counts);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].position, b.path[i].position) << i;
    EXPECT_EQ(a.path[i].normal, b.path[i].normal) << i;
  }
}

// Whether two runs differ in what a user sees: the mask, the blob, the path.
bool differ(const seam::SeamResult& a, const seam::SeamResult& b) {
  if (a.mask != b.mask || a.blob != b.blob || a.counts != b.counts || a.path.size() != b.path.size()) return true;
  for (std::size_t i = 0; i < a.path.size(); ++i)
    if (a.path[i].position != b.path[i].position || a.path[i].normal != b.path[i].normal) return true;
  return false;
}

std::vector<const ParamInfo*> seamParams() {
  std::vector<const ParamInfo*> out;
  for (const auto& p : configParams())
    if (p.pipeline == Pipeline::Seam) out.push_back(&p);
  return out;
}

class SeamRerunEqualsFullRun : public ::testing::TestWithParam<const ParamInfo*> {};

// The green row, and where a key is read only under another setting: the RGB
// limits in RGB mode (limits that take the shaded marker: (120, 190, 40) x 0.5-1);
// the blob size against blobs there are.
Config baseFor(const ParamInfo& p) {
  Config c;
  c.seam.hue = {30, 50};  // the usweep marker is drawn green here
  c.seam.sat = {80, 255};
  if (p.key == "seam.red" || p.key == "seam.green" || p.key == "seam.blue") {
    c.seam.color_space = ColorSpace::Rgb;
    c.seam.red = {40, 160};
    c.seam.green = {80, 255};
    c.seam.blue = {0, 70};
  }
  // Blobs to drop: the butt's stroke split in two by its gap.
  if (p.key == "seam.min_blob_points") c.seam.blob_gap_px = 1;
  return c;
}

// For every key a value whose full run differs from the unperturbed one (else
// the re-runs below compare two equal results), and on it every re-run from a
// stage up to the affected one equals the full run.
TEST_P(SeamRerunEqualsFullRun, FromEveryStageUpToTheAffectedOne) {
  const ParamInfo& p = *GetParam();
  const Config base = baseFor(p);
  const PointCloud& cloud =
      p.key == "seam.blob_gap_px" || p.key == "seam.min_blob_points" ? buttCloud() : markedCloud();
  const seam::SeamResult old = seam::extractSeam(cloud, base.seam);
  // A value whose run gives another result, else one whose run fails.
  Config changed = base, failing;
  seam::SeamResult full;
  bool differs = false, fails = false;
  for (const ParamValue& value : testing::perturbationCandidates(p, p.get(base))) {
    changed = base;
    p.set(changed, value);
    try {
      full = seam::extractSeam(cloud, changed.seam);
      differs = differ(old, full);
    } catch (const Error&) {
      if (!fails) failing = changed;
      fails = true;
    }
    if (differs) break;
  }
  ASSERT_TRUE(differs || fails) << p.key << ": no value tried changes a full run";
  const bool fullFailed = !differs;
  if (fullFailed) changed = failing;
  std::printf("[ changes  ] %s%s\n", p.key.c_str(), fullFailed ? ": the run fails" : "");
  const SeamStage affected = firstAffectedSeamStage(base.seam, changed.seam);
  ASSERT_EQ(static_cast<int>(affected), p.stage) << p.key;
  for (int s = 0; s <= static_cast<int>(affected); ++s) {
    SCOPED_TRACE(p.key + " re-run from stage " + std::to_string(s));
    seam::SeamResult r = old;
    if (fullFailed) {
      EXPECT_THROW(seam::rerunSeamPipeline(cloud, changed.seam, static_cast<SeamStage>(s), r), Error);
      expectSameResult(r, old);
    } else {
      seam::rerunSeamPipeline(cloud, changed.seam, static_cast<SeamStage>(s), r);
      expectSameResult(r, full);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EverySeamKey, SeamRerunEqualsFullRun, ::testing::ValuesIn(seamParams()),
                         [](const ::testing::TestParamInfo<const ParamInfo*>& i) {
                           std::string n = i.param->key;
                           for (char& c : n)
                             if (c == '.') c = '_';
                           return n;
                         });

TEST(SeamRerun, ProgressIsOverallAndNeverGoesBack) {
  SeamParams p;
  p.hue = {30, 50};
  p.sat = {80, 255};
  std::vector<double> seen;
  Progress progress([&](double f, const std::string&) { seen.push_back(f); });
  seam::extractSeam(markedCloud(), p, &progress);
  ASSERT_GE(seen.size(), 5u);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
  EXPECT_EQ(seen.back(), 1.0);
}

}  // namespace
}  // namespace seamline
