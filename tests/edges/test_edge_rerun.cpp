// Re-running from a stage equals a full run with the new config (issue 8): for
// every key of the edge pipeline, and from every stage up to the first one that
// reads it. And a failed or cancelled re-run leaves the result as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <thread>

#include "core/cloud_io.h"
#include "core/config_params.h"
#include "core/errors.h"
#include "edges/edge_pipeline.h"
#include "edges/line_identity.h"
#include "sim/simulator.h"
#include "support/param_perturb.h"

namespace seamline {
namespace {

const PointCloud& sceneCloud() {
  static const PointCloud cloud = [] {
    SimParams sp;
    sp.width = 320;
    sp.height = 240;
    sp.seed = 7;
    return sim::simulate("tjoint", sp).cloud;
  }();
  return cloud;
}

// An inside corner: three seams meeting at a corner.
const PointCloud& cornerCloud() {
  static const PointCloud cloud = [] {
    SimParams sp;
    sp.seed = 9;
    return sim::simulate("corner", sp).cloud;
  }();
  return cloud;
}

// The same seam: nearly parallel and on the same line (endpoints may move more).
void expectSameSeam(const edges::EdgeLine& a, const edges::EdgeLine& b) {
  const Eigen::Vector3d da = (a.p1 - a.p0).normalized(), db = (b.p1 - b.p0).normalized();
  EXPECT_GT(std::abs(da.dot(db)), std::cos(2.0 * M_PI / 180.0));
  const Eigen::Vector3d rel = 0.5 * (b.p0 + b.p1) - a.p0;
  EXPECT_LT((rel - rel.dot(da) * da).norm(), 0.005);
}

// Bit for bit: the same planes, inliers, lines and corners.
void expectSameResult(const edges::EdgeResult& a, const edges::EdgeResult& b) {
  EXPECT_EQ(a.kept_points, b.kept_points);
  EXPECT_EQ(a.voxels, b.voxels);
  if (a.rerun->kept && b.rerun->kept) {
    EXPECT_EQ(*a.rerun->kept, *b.rerun->kept);
  }
  ASSERT_EQ(a.planes.size(), b.planes.size());
  for (std::size_t i = 0; i < a.planes.size(); ++i) {
    EXPECT_EQ(a.planes[i].model.normal, b.planes[i].model.normal) << "plane " << i;
    EXPECT_EQ(a.planes[i].model.d, b.planes[i].model.d) << "plane " << i;
    EXPECT_EQ(a.planes[i].inliers, b.planes[i].inliers) << "plane " << i;
  }
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    EXPECT_EQ(a.lines[i].p0, b.lines[i].p0) << "line " << i;
    EXPECT_EQ(a.lines[i].p1, b.lines[i].p1) << "line " << i;
    EXPECT_EQ(a.lines[i].planes, b.lines[i].planes) << "line " << i;
    EXPECT_EQ(a.lines[i].concave, b.lines[i].concave) << "line " << i;
  }
  ASSERT_EQ(a.corners.size(), b.corners.size());
  for (std::size_t i = 0; i < a.corners.size(); ++i) EXPECT_EQ(a.corners[i].point, b.corners[i].point);
}

// What a user of the result sees differ between two runs ("" when nothing):
// the kept points, planes, lines, corners, cylinders and curves.
std::string firstDifference(const edges::EdgeResult& a, const edges::EdgeResult& b) {
  if (a.kept_points != b.kept_points || (a.rerun->kept && b.rerun->kept && *a.rerun->kept != *b.rerun->kept))
    return "the kept points";
  if (a.planes.size() != b.planes.size()) return "the number of planes";
  for (std::size_t i = 0; i < a.planes.size(); ++i)
    if (a.planes[i].model.normal != b.planes[i].model.normal || a.planes[i].model.d != b.planes[i].model.d ||
        a.planes[i].inliers != b.planes[i].inliers)
      return "plane " + std::to_string(i);
  if (a.lines.size() != b.lines.size()) return "the number of lines";
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    const edges::EdgeLine &x = a.lines[i], &y = b.lines[i];
    if (x.p0 != y.p0 || x.p1 != y.p1 || x.planes != y.planes || x.concave != y.concave || x.joint != y.joint ||
        x.confidence != y.confidence || x.coverage != y.coverage || x.fitup.gap != y.fitup.gap ||
        x.fitup.high_low != y.fitup.high_low || x.fitup.weld_metal != y.fitup.weld_metal ||
        x.fitup.tacks != y.fitup.tacks)
      return "line " + std::to_string(i);
  }
  if (a.corners.size() != b.corners.size()) return "the number of corners";
  for (std::size_t i = 0; i < a.corners.size(); ++i)
    if (a.corners[i].point != b.corners[i].point) return "corner " + std::to_string(i);
  if (a.cylinders.size() != b.cylinders.size()) return "the number of cylinders";
  for (std::size_t i = 0; i < a.cylinders.size(); ++i)
    if (a.cylinders[i].model.point != b.cylinders[i].model.point ||
        a.cylinders[i].model.radius != b.cylinders[i].model.radius || a.cylinders[i].inliers != b.cylinders[i].inliers)
      return "cylinder " + std::to_string(i);
  if (a.curves.size() != b.curves.size()) return "the number of curves";
  for (std::size_t i = 0; i < a.curves.size(); ++i) {
    if (a.curves[i].points.size() != b.curves[i].points.size()) return "curve " + std::to_string(i);
    for (std::size_t k = 0; k < a.curves[i].points.size(); ++k)
      if (a.curves[i].points[k].position != b.curves[i].points[k].position) return "curve " + std::to_string(i);
  }
  return "";
}

std::vector<const ParamInfo*> edgeParams() {
  std::vector<const ParamInfo*> out;
  for (const auto& p : configParams())
    if (p.pipeline == Pipeline::Edges) out.push_back(&p);
  return out;
}

// The clouds a key's perturbation is tried on: most keys change the T joint;
// corners, cylinders, laps and the merge of noise slices need their own parts.
// Each is simulated when first used (ctest runs every case in a process of its own).
struct Scene {
  const char* name;
  const PointCloud& (*cloud)();
};

PointCloud simulated(const char* scene, double distance) {
  SimParams sp;
  sp.width = 320;
  sp.height = 240;
  sp.seed = 7;
  if (distance > 0) {
    sp.distance = distance;
    sp.width = 640;
    sp.height = 480;
  }
  return sim::simulate(scene, sp).cloud;
}

const PointCloud& pipeCloud() {
  static const PointCloud c = simulated("pipe", 0);
  return c;
}

const std::vector<Scene>& scenes() {
  static const std::vector<Scene> all = {{"tjoint", &sceneCloud},
                                         {"corner", &cornerCloud},
                                         {"pipe", &pipeCloud},
                                         {"two pipes",  // the pipe's cloud and a copy 0.35 m to the side, as two views
                                          []() -> const PointCloud& {
                                            static const PointCloud c = [] {
                                              PointCloud other = pipeCloud();
                                              for (auto& q : other.points) q.x() += 0.35f;
                                              other.sensor_origin.x() += 0.35f;
                                              return concatenateClouds({pipeCloud(), other});
                                            }();
                                            return c;
                                          }},
                                         {"lapjoint",
                                          []() -> const PointCloud& {
                                            static const PointCloud c = simulated("lapjoint", 0);
                                            return c;
                                          }},
                                         {"far T joint",  // the Kinect's noise at 1.6 m (3.9 mm) slices its planes
                                          []() -> const PointCloud& {
                                            static const PointCloud c = simulated("tjoint", 1.6);
                                            return c;
                                          }}};
  return all;
}

// The scenes in the order they are tried for a key: the one its section needs
// first (only to keep the test quick; every scene is tried in the end).
std::vector<Scene> scenesFor(const ParamInfo& p) {
  const bool merge = p.section() == "merge" || p.key.rfind("lines.duplicate_", 0) == 0;
  const bool lap = p.key.rfind("lines.lap_", 0) == 0 || p.key == "lines.max_root_opening";
  const std::string first = p.key == "cylinders.max_cylinders" ? "two pipes"
                            : p.section() == "cylinders"       ? "pipe"
                            : merge                            ? "far T joint"
                            : lap                              ? "lapjoint"
                            : p.section() == "corners"         ? "corner"
                                                               : "tjoint";
  std::vector<Scene> out;
  for (const Scene& s : scenes())
    if (s.name == first) out.push_back(s);
  for (const Scene& s : scenes())
    if (s.name != first) out.push_back(s);
  return out;
}

// The defaults, except where a key is read only under another setting: the
// pass-through's switch matters only with a box that cuts, the position only
// when the viewpoint is not the file's, the file's switch only against a
// position that differs from the sensor's (one behind the part flips the sides).
Config baseFor(const ParamInfo& p) {
  Config c;
  if (p.key == "passthrough.enabled") findParam("passthrough.x")->set(c, Range{-0.1, 0.1});
  if (p.key == "viewpoint.position") findParam("viewpoint.from_file")->set(c, false);
  if (p.key == "viewpoint.from_file") findParam("viewpoint.position")->set(c, Eigen::Vector3d(0, 0, 3));
  if (p.key == "adjacency.kf") findParam("adjacency.method")->set(c, std::string("kf"));
  // Duplicate lines come from the slices of one surface that the merge would join.
  if (p.key.rfind("lines.duplicate_", 0) == 0) findParam("merge.enabled")->set(c, false);
  return c;
}

// A key's value and cloud where the full run differs from the unperturbed one.
struct Perturbation {
  const PointCloud* cloud = nullptr;
  const char* scene = "";
  Config changed;
  edges::EdgeResult old, full;
  bool failed = false;     // the changed run throws (then the re-runs must too)
  std::string difference;  // what differs; empty: nothing found
};

// The first scene where a value makes a difference; there the first value whose
// run gives another result, else the first whose run fails.
Perturbation findPerturbation(const ParamInfo& p, const Config& before) {
  Perturbation out;
  for (const Scene& scene : scenesFor(p)) {
    out.old = edges::runEdgePipeline(scene.cloud(), before.edges);
    std::optional<Config> failing;
    for (const ParamValue& value : testing::perturbationCandidates(p, p.get(before))) {
      Config changed = before;
      p.set(changed, value);
      try {
        out.full = edges::runEdgePipeline(scene.cloud(), changed.edges);
        out.difference = firstDifference(out.old, out.full);
      } catch (const Error&) {
        if (!failing) failing = changed;
        continue;
      }
      if (!out.difference.empty()) {
        out.changed = changed;
        break;
      }
    }
    if (out.difference.empty() && failing) {
      out.changed = *failing;
      out.failed = true;
      out.difference = "the run fails";
    }
    if (!out.difference.empty()) {
      out.cloud = &scene.cloud();
      out.scene = scene.name;
      return out;
    }
  }
  return out;
}

class RerunEqualsFullRun : public ::testing::TestWithParam<const ParamInfo*> {};

// For every key: a cloud and a value where the perturbed full run differs from
// the unperturbed one (else the re-runs would compare two equal results), and on
// it every re-run from a stage up to the affected one equals the full run.
TEST_P(RerunEqualsFullRun, FromEveryStageUpToTheAffectedOne) {
  const ParamInfo& p = *GetParam();
  const Config before = baseFor(p);
  const Perturbation found = findPerturbation(p, before);
  ASSERT_FALSE(found.difference.empty()) << p.key << ": no value tried changes a full run on any scene";
  std::printf("[ changes  ] %s on the %s: %s\n", p.key.c_str(), found.scene, found.difference.c_str());
  const Config& changed = found.changed;
  const PointCloud* cloud = found.cloud;
  const edges::EdgeResult &old = found.old, &full = found.full;
  const bool fullFailed = found.failed;
  const EdgeStage affected = firstAffectedStage(before.edges, changed.edges);
  ASSERT_EQ(static_cast<int>(affected), p.stage) << p.key;
  for (int s = 0; s <= static_cast<int>(affected); ++s) {
    SCOPED_TRACE(p.key + " re-run from stage " + std::to_string(s));
    edges::EdgeResult r = old;
    if (fullFailed) {
      EXPECT_THROW(edges::rerunEdgePipeline(*cloud, changed.edges, static_cast<EdgeStage>(s), r), Error);
      expectSameResult(r, old);  // the strong guarantee
    } else {
      edges::rerunEdgePipeline(*cloud, changed.edges, static_cast<EdgeStage>(s), r);
      expectSameResult(r, full);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryEdgeKey, RerunEqualsFullRun, ::testing::ValuesIn(edgeParams()),
                         [](const ::testing::TestParamInfo<const ParamInfo*>& i) {
                           std::string n = i.param->key;
                           for (char& c : n)
                             if (c == '.') c = '_';
                           return n;
                         });

TEST(EdgeRerun, CancelledMidRunLeavesTheResultIntact) {
  const EdgeConfig config;
  const edges::EdgeResult old = edges::runEdgePipeline(sceneCloud(), config);
  EdgeConfig changed = config;
  changed.planes.voxel_size = 0.004;
  edges::EdgeResult r = old;
  // Cancel from another thread once the planes stage has started.
  std::atomic<bool> inPlanes{false};
  Progress progress([&](double, const std::string& stage) {
    if (stage == "planes") inPlanes = true;
  });
  std::thread canceller([&] {
    while (!inPlanes) std::this_thread::yield();
    progress.cancel();
  });
  EXPECT_THROW(edges::rerunEdgePipeline(sceneCloud(), changed, EdgeStage::Planes, r, &progress), CancelledError);
  canceller.join();
  expectSameResult(r, old);
  EXPECT_EQ(r.rerun->grid, old.rerun->grid);  // the very same grid
}

TEST(EdgeRerun, FailedRunLeavesTheResultIntact) {
  const EdgeConfig config;
  const edges::EdgeResult old = edges::runEdgePipeline(sceneCloud(), config);
  EdgeConfig empty = config;
  empty.passthrough.z = Range{100, 101};  // nothing there
  edges::EdgeResult r = old;
  EXPECT_THROW(edges::rerunEdgePipeline(sceneCloud(), empty, EdgeStage::PassThrough, r), Error);
  expectSameResult(r, old);
}

TEST(EdgeRerun, ProgressIsOverallAndNeverGoesBack) {
  std::vector<std::pair<double, std::string>> seen;
  Progress progress([&](double f, const std::string& stage) { seen.emplace_back(f, stage); });
  edges::runEdgePipeline(sceneCloud(), EdgeConfig{}, &progress);
  ASSERT_GT(seen.size(), 6u);
  for (std::size_t i = 1; i < seen.size(); ++i)
    EXPECT_GE(seen[i].first, seen[i - 1].first) << seen[i - 1].second << " then " << seen[i].second;
  EXPECT_EQ(seen.back().first, 1.0);
  // Each stage reports inside its own share: the lines come after 90 %.
  for (const auto& [f, stage] : seen)
    if (stage == "lines") {
      EXPECT_GE(f, 0.9);
    }
}

TEST(LineIdentity, UidsSurviveARerunAndNewLinesGetNewOnes) {
  const EdgeConfig config;
  edges::EdgeResult r = edges::runEdgePipeline(cornerCloud(), config);
  ASSERT_GE(r.lines.size(), 2u);
  std::vector<int> uids;
  for (const auto& l : r.lines) uids.push_back(l.uid);
  std::sort(uids.begin(), uids.end());
  for (std::size_t i = 0; i < uids.size(); ++i) EXPECT_EQ(uids[i], static_cast<int>(i));

  // One more refit moves the planes a little: the same seams keep their uid.
  EdgeConfig refit = config;
  refit.planes.refine_iterations = 4;
  edges::EdgeResult again = r;
  edges::rerunEdgePipeline(cornerCloud(), refit, EdgeStage::Planes, again);
  ASSERT_EQ(again.lines.size(), r.lines.size());
  EXPECT_EQ(again.next_line_uid, r.next_line_uid);
  for (const auto& l : again.lines) {
    const auto same =
        std::find_if(r.lines.begin(), r.lines.end(), [&](const edges::EdgeLine& o) { return o.uid == l.uid; });
    ASSERT_NE(same, r.lines.end()) << "line " << l.id << " got a new uid " << l.uid;
    expectSameSeam(*same, l);
  }

  // Longer minimum length drops short lines; the rest keep their uid.
  EdgeConfig longer = config;
  double shortest = 1e9;
  for (const auto& l : r.lines) shortest = std::min(shortest, l.length());
  longer.lines.min_length = shortest + 1e-3;
  edges::EdgeResult fewer = r;
  edges::rerunEdgePipeline(cornerCloud(), longer, EdgeStage::Lines, fewer);
  ASSERT_LT(fewer.lines.size(), r.lines.size());
  for (const auto& l : fewer.lines) {
    const auto same =
        std::find_if(r.lines.begin(), r.lines.end(), [&](const edges::EdgeLine& o) { return o.uid == l.uid; });
    ASSERT_NE(same, r.lines.end());
    expectSameSeam(*same, l);
  }
  // Back to the short minimum: the dropped line returns as a new seam, with a fresh uid.
  edges::EdgeResult back = fewer;
  edges::rerunEdgePipeline(cornerCloud(), config, EdgeStage::Lines, back);
  EXPECT_EQ(back.lines.size(), r.lines.size());
  EXPECT_EQ(back.next_line_uid, static_cast<int>(r.lines.size() + (r.lines.size() - fewer.lines.size())));
}

// The workbench drops the re-run data when memory is short: every copy sharing
// it loses it, a re-run then starts from the pass-through, gives the full run's
// result and still carries the lines' uids over.
TEST(EdgeRerun, DroppedRerunDataIsRebuiltAndUidsCarryOver) {
  const EdgeConfig config;
  const edges::EdgeResult old = edges::runEdgePipeline(cornerCloud(), config);
  ASSERT_GE(old.lines.size(), 2u);
  EXPECT_GT(edges::rerunDataBytes(old), old.kept_points * 2);  // at least the kept list
  EdgeConfig longer = config;
  longer.lines.min_length = 0.05;
  edges::EdgeResult shared = old;
  edges::rerunEdgePipeline(cornerCloud(), longer, EdgeStage::Lines, shared);
  EXPECT_EQ(shared.rerun, old.rerun);  // a re-run from the lines shares the data

  edges::dropRerunData(shared);
  EXPECT_EQ(old.rerun->grid, nullptr);  // dropped for every copy
  EXPECT_EQ(old.rerun->kept, nullptr);
  EXPECT_EQ(edges::rerunDataBytes(old), 0u);
  EXPECT_EQ(edges::rerunStart(old, EdgeStage::Lines), EdgeStage::PassThrough);
  EXPECT_EQ(edges::rerunStart(old, EdgeStage::None), EdgeStage::None);

  // A corners-only change needs none of it: nothing is rebuilt, and the result
  // is a full run's with that change.
  EXPECT_EQ(edges::rerunStart(old, EdgeStage::Corners), EdgeStage::Corners);
  EdgeConfig nearer = config;
  nearer.corners.max_distance = 0.0005;
  edges::EdgeResult cornersOnly = old;
  edges::rerunEdgePipeline(cornerCloud(), nearer, EdgeStage::Corners, cornersOnly);
  EXPECT_EQ(cornersOnly.rerun->grid, nullptr);
  EXPECT_EQ(cornersOnly.rerun->kept, nullptr);
  EXPECT_LT(cornersOnly.corners.size(), old.corners.size());
  expectSameResult(cornersOnly, edges::runEdgePipeline(cornerCloud(), nearer));

  edges::EdgeResult again = shared;
  edges::rerunEdgePipeline(cornerCloud(), config, EdgeStage::Lines, again);
  expectSameResult(again, old);
  ASSERT_NE(again.rerun->grid, nullptr);  // rebuilt, in a holder of its own
  EXPECT_EQ(old.rerun->grid, nullptr);
  EXPECT_EQ(again.next_line_uid, old.next_line_uid);
  for (std::size_t i = 0; i < again.lines.size(); ++i) EXPECT_EQ(again.lines[i].uid, old.lines[i].uid) << i;

  // Only the grid gone: the pass-through's output is reused.
  edges::EdgeResult gridless = again;
  gridless.rerun = std::make_shared<edges::RerunData>(edges::RerunData{again.rerun->kept, nullptr});
  EXPECT_EQ(edges::rerunStart(gridless, EdgeStage::Lines), EdgeStage::Planes);
  EXPECT_EQ(edges::rerunStart(gridless, EdgeStage::PassThrough), EdgeStage::PassThrough);
  edges::rerunEdgePipeline(cornerCloud(), longer, EdgeStage::Lines, gridless);
  EXPECT_EQ(gridless.rerun->kept, again.rerun->kept);
  expectSameResult(gridless, shared);
}

TEST(LineIdentity, DifferentSeamsDoNotMatch) {
  edges::EdgeResult r = edges::runEdgePipeline(cornerCloud(), EdgeConfig{});
  ASSERT_GE(r.lines.size(), 2u);
  // Every line matches itself and only itself.
  const auto match = edges::matchLines(r.lines, r.planes, r.lines, r.planes, edges::LineMatchParams{});
  for (std::size_t j = 0; j < match.size(); ++j) EXPECT_EQ(match[j], static_cast<int>(j));
  // Moved by 2 cm along a plane normal: no longer the same seam.
  std::vector<edges::EdgeLine> moved = r.lines;
  for (auto& l : moved) {
    l.p0 += 0.02 * r.planes[l.planes[0]].model.normal;
    l.p1 += 0.02 * r.planes[l.planes[0]].model.normal;
  }
  for (int m : edges::matchLines(r.lines, r.planes, moved, r.planes, edges::LineMatchParams{})) EXPECT_EQ(m, -1);
}

}  // namespace
}  // namespace seamline
