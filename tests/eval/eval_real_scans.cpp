// Evaluation on real captures (../shared/real-scans): a report per scan and the
// acceptance checks of issue 2 on the 45 deg T joint. See docs/edge-pipeline.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "core/cloud_io.h"
#include "core/config.h"
#include "edges/edge_pipeline.h"
#include "edges/edge_report.h"

namespace seamline {
namespace {

std::string scan(const std::string& name) { return std::string(SEAMLINE_REAL_SCANS) + "/" + name; }

using PairSet = std::set<std::pair<int, int>>;

// Prints the planes and lines per adjacency method, and checks what holds on any
// scan: the methods share the planes (adjacency comes after them), the planes'
// inliers are distinct points of the cloud within the threshold, every line joins
// two different planes at least lines.min_plane_angle_deg apart and is at least
// lines.min_length long, and "all" (both rules) keeps no pair that "points" or
// "kf" alone rejects.
void report(const std::string& name, const EdgeConfig& cfg) {
  SCOPED_TRACE(name);
  const PointCloud cloud = loadCloud(scan(name));
  std::map<std::string, PairSet> pairs;
  std::vector<edges::Plane> firstPlanes;
  for (const char* method : {"points", "kf", "both", "all"}) {
    SCOPED_TRACE(method);
    EdgeConfig c = cfg;
    c.adjacency.method = *parseEnum<AdjacencyMethod>(method);
    const edges::EdgeResult r = edges::runEdgePipeline(cloud, c);
    int concave = 0;
    for (const auto& l : r.lines) concave += l.concave;
    std::printf("%-36s adjacency %-6s: %2zu planes, %2zu lines (%d concave), %zu corners, %.0f ms\n", name.c_str(),
                method, r.planes.size(), r.lines.size(), concave, r.corners.size(), r.total_ms);
    EXPECT_GE(r.planes.size(), 2u);
    std::vector<std::uint8_t> owner(cloud.size(), 0);
    for (const auto& p : r.planes) {
      EXPECT_NEAR(p.model.normal.norm(), 1.0, 1e-9);
      EXPECT_LE(p.rms, c.planes.distance_threshold);
      for (auto i : p.inliers) {
        ASSERT_LT(i, cloud.size());
        EXPECT_EQ(owner[i]++, 0) << "point " << i << " is an inlier of two planes";
        EXPECT_LE(std::abs(p.model.signedDistance(cloud.points[i].cast<double>())), c.planes.distance_threshold + 1e-6);
      }
    }
    if (firstPlanes.empty()) {
      firstPlanes = r.planes;
    } else {
      ASSERT_EQ(r.planes.size(), firstPlanes.size()) << "the adjacency method changed the planes";
      for (std::size_t k = 0; k < r.planes.size(); ++k) {
        EXPECT_EQ(r.planes[k].model.normal, firstPlanes[k].model.normal);
        EXPECT_EQ(r.planes[k].inliers.size(), firstPlanes[k].inliers.size());
      }
    }
    for (const auto& l : r.lines) {
      EXPECT_NE(l.planes[0], l.planes[1]);
      EXPECT_GE(l.planes[0], 0);
      EXPECT_LT(l.planes[1], static_cast<int>(r.planes.size()));
      EXPECT_GE(l.length(), c.lines.min_length - 1e-9);
      const double angle = std::min(l.angle_deg, 180.0 - l.angle_deg);
      EXPECT_GE(angle, c.lines.min_plane_angle_deg - 1e-6) << "line " << l.id;
      pairs[method].insert({std::min(l.planes[0], l.planes[1]), std::max(l.planes[0], l.planes[1])});
    }
    if (std::string(method) != "points") continue;
    for (const auto& p : r.planes)
      std::printf("    plane %2d  n (%6.3f %6.3f %6.3f)  d %7.3f  %6zu points  rms %.1f mm  centroid (%.3f %.3f %.3f)\n",
                  p.id, p.model.normal.x(), p.model.normal.y(), p.model.normal.z(), p.model.d, p.inliers.size(),
                  p.rms * 1000, p.centroid.x(), p.centroid.y(), p.centroid.z());
    for (const auto& l : r.lines)
      std::printf("    line %2d  planes %d-%d  %5.1f deg  %-7s  %.3f m\n", l.id, l.planes[0], l.planes[1], l.angle_deg,
                  l.concave ? "concave" : "convex", l.length());
  }
  for (const auto& pr : pairs["all"]) {
    EXPECT_TRUE(pairs["points"].count(pr)) << "'all' joined planes " << pr.first << "-" << pr.second << " that 'points' did not";
    EXPECT_TRUE(pairs["kf"].count(pr)) << "'all' joined planes " << pr.first << "-" << pr.second << " that 'kf' did not";
  }
  EXPECT_FALSE(pairs["points"].empty()) << "no seam at all";
}

EdgeConfig robotCell() {
  // The cell is 9 m across; the workpiece region is the table near the origin.
  EdgeConfig c;
  c.passthrough.x = Range{-1.0, 1.0};
  c.passthrough.y = Range{-1.5, 0.5};
  c.passthrough.z = Range{-0.2, 1.0};
  return c;
}

TEST(RealScans, Report) {
  report("table_tee_45deg_long_clamps.pcd", EdgeConfig{});
  report("plate_square_tube.pcd", EdgeConfig{});
  report("two_plates_rgb.pcd", EdgeConfig{});
  report("d435i_table_parts.pcd", EdgeConfig{});
  report("lidar_robot_cell.pcd", EdgeConfig{});
  report("lidar_robot_cell.pcd", robotCell());
}

double angleTo(const Eigen::Vector3d& n, const Eigen::Vector3d& ref) {
  return std::acos(std::min(1.0, std::abs(n.dot(ref.normalized())))) * 180.0 / M_PI;
}

TEST(RealScans, TeeJointTableIsOnePlaneWebFacesAndFilletFound) {
  const PointCloud cloud = loadCloud(scan("table_tee_45deg_long_clamps.pcd"));
  const edges::EdgeResult r = edges::runEdgePipeline(cloud, EdgeConfig{});
  // The table: the largest horizontal plane near z = 0, and no slices of it, i.e. no
  // other parallel plane within noise of it (3 x the larger rms, at least 5 mm).
  int table = -1;
  for (const auto& p : r.planes)
    if (table < 0 && angleTo(p.model.normal, {0, 0, 1}) < 5 && std::abs(p.centroid.z()) < 0.01) table = p.id;
  ASSERT_GE(table, 0);
  const edges::Plane& t = r.planes[table];
  EXPECT_GT(t.inliers.size(), cloud.size() / 3) << "the table should hold most of the scan";
  for (const auto& p : r.planes) {
    if (p.id == table || angleTo(p.model.normal, t.model.normal) > 5) continue;
    const double gap = std::abs(t.model.signedDistance(p.centroid));
    EXPECT_GT(gap, std::max(0.005, 3 * std::max(p.rms, t.rms))) << "plane " << p.id << " is a slice of the table";
  }
  // The web faces.
  int faceA = -1, faceB = -1;
  for (const auto& p : r.planes) {
    if (faceA < 0 && angleTo(p.model.normal, {0.71, -0.70, 0}) < 5) faceA = p.id;
    if (faceB < 0 && angleTo(p.model.normal, {0.72, 0.69, 0}) < 5) faceB = p.id;
  }
  EXPECT_GE(faceA, 0);
  EXPECT_GE(faceB, 0);
  // The fillet seams are among at most 10 lines: a concave table-web line.
  EXPECT_LE(r.lines.size(), 10u);
  int fillets = 0;
  for (const auto& l : r.lines) {
    const bool withTable = l.planes[0] == table || l.planes[1] == table;
    const bool withWeb = l.planes[0] == faceA || l.planes[1] == faceA || l.planes[0] == faceB || l.planes[1] == faceB;
    if (withTable && withWeb && l.concave && l.length() > 0.05) ++fillets;
  }
  EXPECT_GE(fillets, 1);
  // The scan's VIEWPOINT is the origin, on the table: the sides come from the data.
  EXPECT_TRUE(r.sides_from_data);
  EXPECT_TRUE(r.scale.line_scanner) << edges::describeScale(r);
}

// The square tube standing on a tilted plate (issue 11): the fillets of the
// faces the sensor saw are reported and concave, among a few lines.
TEST(RealScans, SquareTubeFilletsAreConcave) {
  const PointCloud cloud = loadCloud(scan("plate_square_tube.pcd"));
  const edges::EdgeResult r = edges::runEdgePipeline(cloud, EdgeConfig{});
  std::printf("%s\n", edges::describeScale(r).c_str());
  EXPECT_TRUE(r.sides_from_data);
  EXPECT_LE(r.lines.size(), 10u);
  // The plates: nearly horizontal (the plate is tilted a few degrees); the tube's
  // faces: nearly vertical, above the plate.
  auto horizontal = [&](int id) { return angleTo(r.planes[id].model.normal, {0, 0, 1}) < 10; };
  auto vertical = [&](int id) { return angleTo(r.planes[id].model.normal, {0, 0, 1}) > 80; };
  int fillets = 0;
  for (const auto& l : r.lines) {
    const bool plateFace = (horizontal(l.planes[0]) && vertical(l.planes[1])) ||
                           (vertical(l.planes[0]) && horizontal(l.planes[1]));
    if (!plateFace) continue;
    // Where a face meets a plate below it: the bottom of the tube.
    const int face = vertical(l.planes[0]) ? l.planes[0] : l.planes[1];
    const double bottom = std::min(l.p0.z(), l.p1.z());
    if (bottom > r.planes[face].min.z() + 0.03) continue;
    EXPECT_TRUE(l.concave) << "line " << l.id << " (a tube face on the plate) is labelled convex";
    EXPECT_TRUE(r.planes[face].oriented_by_viewpoint) << "plane " << face << ": the side of a tube face is a guess";
    EXPECT_GT(l.length(), 0.04);
    fillets += l.concave;
    std::printf("    fillet: line %d, planes %d-%d, %.3f m, %s\n", l.id, l.planes[0], l.planes[1], l.length(),
                l.concave ? "concave" : "convex");
  }
  EXPECT_GE(fillets, 1) << "no fillet of the tube on the plate";
}

}  // namespace
}  // namespace seamline
