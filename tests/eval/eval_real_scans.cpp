// Evaluation on real captures (../shared/real-scans): a report per scan and the
// acceptance checks of issue 2 on the 45 deg T joint. See docs/edge-pipeline.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <Eigen/Eigenvalues>

#include "core/cloud_io.h"
#include "core/config.h"
#include "edges/edge_pipeline.h"
#include "edges/edge_report.h"
#include "edges/intersection_lines.h"

namespace seamline {
namespace {

std::string scan(const std::string& name) { return std::string(SEAMLINE_REAL_SCANS) + "/" + name; }

using PairSet = std::set<std::pair<int, int>>;

// Prints the planes and lines per adjacency method, and checks what holds on any
// scan: the methods share the planes (adjacency comes after them), the planes'
// inliers are distinct points of the cloud within the threshold, every line joins
// two different planes at least lines.min_plane_angle_deg apart (butt and lap
// seams: parallel plates) and is at least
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
      // Butt and lap seams join parallel plates; every other line two planes apart.
      const double angle = std::min(l.angle_deg, 180.0 - l.angle_deg);
      if (l.joint != JointKind::Butt && l.joint != JointKind::Lap) {
        EXPECT_GE(angle, c.lines.min_plane_angle_deg - 1e-6) << "line " << l.id;
      }
      pairs[method].insert({std::min(l.planes[0], l.planes[1]), std::max(l.planes[0], l.planes[1])});
    }
    if (std::string(method) != "points") continue;
    for (const auto& p : r.planes)
      std::printf(
          "    plane %2d  n (%6.3f %6.3f %6.3f)  d %7.3f  %6zu points  rms %.1f mm  centroid (%.3f %.3f %.3f)\n", p.id,
          p.model.normal.x(), p.model.normal.y(), p.model.normal.z(), p.model.d, p.inliers.size(), p.rms * 1000,
          p.centroid.x(), p.centroid.y(), p.centroid.z());
    for (const auto& l : r.lines)
      std::printf("    line %2d  planes %d-%d  %5.1f deg  %-7s  %.3f m\n", l.id, l.planes[0], l.planes[1], l.angle_deg,
                  l.concave ? "concave" : "convex", l.length());
  }
  for (const auto& pr : pairs["all"]) {
    EXPECT_TRUE(pairs["points"].count(pr))
        << "'all' joined planes " << pr.first << "-" << pr.second << " that 'points' did not";
    EXPECT_TRUE(pairs["kf"].count(pr)) << "'all' joined planes " << pr.first << "-" << pr.second
                                       << " that 'kf' did not";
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
    const bool plateFace =
        (horizontal(l.planes[0]) && vertical(l.planes[1])) || (vertical(l.planes[0]) && horizontal(l.planes[1]));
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

// Truth measured by hand (docs/edge-pipeline.md, "Real scans: the truth"):
// a plane least-squares fitted, trimmed three times at 3 rms, to the points of a
// hand-picked region (a box, and within a band of a rough plane read off the
// scan's profiles); a seam is the intersection of two such planes, from `a0` to
// `a1` along it (the face's points nearest the root, 5th to 95th percentile).
struct Region {
  Eigen::Vector3d lo, hi;   // the box
  Eigen::Vector3d rough_n;  // the rough plane n . x + d = 0, and the band around it
  double rough_d = 0, band = 1;
};

edges::PlaneModel fitRegion(const PointCloud& cloud, const Region& r, std::size_t* count) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& q : cloud.points) {
    if (!isFinite(q)) continue;
    const Eigen::Vector3d p = q.cast<double>();
    if ((p.array() < r.lo.array()).any() || (p.array() > r.hi.array()).any()) continue;
    if (std::abs(r.rough_n.normalized().dot(p) + r.rough_d) > r.band) continue;
    pts.push_back(p);
  }
  edges::PlaneModel m;
  for (int it = 0; it < 4 && pts.size() >= 3; ++it) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : pts) c += p;
    c /= double(pts.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) C += (p - c) * (p - c).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    m.normal = es.eigenvectors().col(0);
    m.d = -m.normal.dot(c);
    const double rms = std::sqrt(es.eigenvalues()[0] / double(pts.size()));
    std::vector<Eigen::Vector3d> kept;
    for (const auto& p : pts)
      if (std::abs(m.signedDistance(p)) < 3 * rms) kept.push_back(p);
    pts.swap(kept);
  }
  if (count) *count = pts.size();
  return m;
}

struct HandSeam {
  const char* name;
  Region face, base;
  Region root;  // the face's points near the root: their extent along the line is the seam's
};

void checkHandSeams(const std::string& file, const std::vector<HandSeam>& seams) {
  SCOPED_TRACE(file);
  const PointCloud cloud = loadCloud(scan(file));
  const edges::EdgeResult r = edges::runEdgePipeline(cloud, EdgeConfig{});
  for (const auto& h : seams) {
    std::size_t nf = 0, nb = 0;
    const edges::PlaneModel f = fitRegion(cloud, h.face, &nf), b = fitRegion(cloud, h.base, &nb);
    edges::Line3 line;
    ASSERT_TRUE(edges::intersectPlanes(f, b, line)) << h.name;
    std::vector<double> t;
    for (const auto& q : cloud.points) {
      if (!isFinite(q)) continue;
      const Eigen::Vector3d p = q.cast<double>();
      const Region& g = h.root;
      if ((p.array() < g.lo.array()).any() || (p.array() > g.hi.array()).any()) continue;
      if (std::abs(f.signedDistance(p)) < g.band) t.push_back((p - line.point).dot(line.dir));
    }
    ASSERT_GT(t.size(), 20u) << h.name;
    std::sort(t.begin(), t.end());
    const Eigen::Vector3d p0 = line.point + t[t.size() / 20] * line.dir,
                          p1 = line.point + t[t.size() * 19 / 20] * line.dir;
    // The engine's best concave line for it.
    double bestPos = 1e9, bestAngle = 0, bestEnd = 0;
    const edges::EdgeLine* best = nullptr;
    for (const auto& l : r.lines) {
      if (!l.concave) continue;
      const Eigen::Vector3d d = (l.p1 - l.p0).normalized();
      const Eigen::Vector3d m = 0.5 * (p0 + p1) - l.p0;
      const double pos = (m - m.dot(d) * d).norm();
      const double angle = std::acos(std::min(1.0, std::abs(d.dot(line.dir)))) * 180 / M_PI;
      if (angle > 5 || pos >= bestPos) continue;
      bestPos = pos;
      bestAngle = angle;
      bestEnd =
          std::max(std::min((p0 - l.p0).norm(), (p0 - l.p1).norm()), std::min((p1 - l.p0).norm(), (p1 - l.p1).norm()));
      best = &l;
    }
    std::printf("%-34s %-22s truth (%.4f %.4f %.4f)-(%.4f %.4f %.4f), %.3f m, planes of %zu and %zu points; ",
                file.c_str(), h.name, p0.x(), p0.y(), p0.z(), p1.x(), p1.y(), p1.z(), (p1 - p0).norm(), nf, nb);
    if (!best) {
      std::printf("NOT FOUND\n");
      ADD_FAILURE() << h.name << " not found";
      continue;
    }
    std::printf("line %d (%s): %.2f mm, %.2f deg, ends within %.1f mm\n", best->id, enumName(best->joint),
                bestPos * 1000, bestAngle, bestEnd * 1000);
    EXPECT_LT(bestPos, 0.0025) << h.name;
    EXPECT_LT(bestAngle, 2.0) << h.name;
    EXPECT_EQ(best->joint, JointKind::Fillet) << h.name;
  }
}

TEST(RealScans, HandMeasuredFilletsAreFound) {
  using V = Eigen::Vector3d;
  const V up(0, 0, 1), faceA(-0.714, 0.700, 0), faceB(0.718, 0.696, 0.005);
  // The T joint: face A (the bar's side) on the table, face B (the upright's
  // front) on the bar's top, 45 mm above the table (docs: what the scan holds).
  checkHandSeams("table_tee_45deg_long_clamps.pcd", {{"face A on the table",
                                                      {V(0.07, -0.62, 0.012), V(0.23, -0.45, 0.04), faceA, 0.48, 0.006},
                                                      {V(0.18, -0.40, -0.02), V(0.34, -0.20, 0.012), up, 0.002, 0.01},
                                                      {V(0.0, -0.7, -0.01), V(0.4, -0.4, 0.012), up, 0, 0.004}},
                                                     {"face B on the bar's top",
                                                      {V(0.11, -0.62, 0.06), V(0.16, -0.56, 0.20), faceB, 0.317, 0.006},
                                                      {V(0.13, -0.61, 0.035), V(0.20, -0.55, 0.055), up, -0.045, 0.006},
                                                      {V(0.10, -0.63, 0.04), V(0.17, -0.55, 0.06), up, 0, 0.004}}});
  // The square tube: its front face, the one face seen by more than 150 points
  // that meets the plate in view (962 points; the others: 94, 89, and 260 on the
  // back wall's inside above the rim), on the plate in front of it.
  checkHandSeams("plate_square_tube.pcd", {{"front face on the plate",
                                            {V(-0.145, -0.10, 0.175), V(-0.075, -0.08, 0.25), V(0, 1, 0), 0.09, 0.012},
                                            {V(-0.16, -0.16, 0.14), V(-0.06, -0.11, 0.19), up, -0.16, 0.015},
                                            {V(-0.145, -0.10, 0.16), V(-0.075, -0.08, 0.185), up, 0, 0.004}}});
}

}  // namespace
}  // namespace seamline
