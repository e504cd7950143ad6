#pragma once
// Steps 6-9 of method A: which planes touch, their intersection lines, and the
// segments of those lines where both planes really have points.
#include <vector>

#include "core/config.h"
#include "core/progress.h"
#include "core/types.h"
#include "edges/edge_types.h"

namespace seamline::edges {

struct Line3 {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // the line's point nearest the origin
  Eigen::Vector3d dir = Eigen::Vector3d::UnitX();   // unit
};

// False when the planes are (nearly) parallel.
bool intersectPlanes(const PlaneModel& a, const PlaneModel& b, Line3& out);

struct Interval {
  double t0 = 0, t1 = 0;
  int count = 0;
  double length() const { return t1 - t0; }
};

// Sorts `t` and splits it where consecutive values are more than max_gap apart.
std::vector<Interval> runsOf(std::vector<double> t, double max_gap);
// runsOf, then at each end of a run as many values dropped as its median density
// puts in 0.6 `bin`: a few flying pixels or noisy extremes should not stretch a
// seam past the part's end, and a true end moves by about that much.
std::vector<Interval> denseRunsOf(std::vector<double> t, double max_gap, double bin);
// Pieces where a run of `a` and a run of `b` overlap by at least min_length.
std::vector<Interval> overlapRuns(const std::vector<Interval>& a, const std::vector<Interval>& b, double min_length);

// The paper's rule, read as "close enough to touch": the centroids are no
// farther apart on any axis than kf times the sum of the two extents on it.
bool kfAdjacent(const Plane& a, const Plane& b, double kf);

// What the line stage knows beyond the parameters (all optional: without it
// lines come from the points within adjacency.near_distance only, as in the
// published method).
struct LineContext {
  const CompactIndices* kept = nullptr;  // the grid's points: needed for the weld metal (max_fill > 0)
  const ViewSensors* sensors = nullptr;  // with a grid split by capture: concavity from what each sensor saw
  double threshold = 0.005;              // m: planes.distance_threshold
  double max_fill = 0;                   // m: adjacency.max_fill; 0: no fill bridged
  double floor = 0.003;                  // m: the sensor's own rounding of a sharp corner (no weld metal below)
  double bin = 0.005;                    // m: the steps along a seam in which its fit-up is measured
};

// All lines between adjacent planes, trimmed, with angle, concavity and (with
// a context) the weld metal at their root; ids unset.
std::vector<EdgeLine> findLines(const PointCloud& cloud, const VoxelGrid& grid, const std::vector<Plane>& planes,
                                const AdjacencyParams& adjacency, const LineParams& lines, Progress* progress = nullptr,
                                const LineContext* context = nullptr);

// The paper's future work: of nearly collinear, overlapping lines keep the best
// supported. With `planes` (ids as in the lines), two lines are duplicates only
// when their planes face the same ways (slices of the same surfaces): the two
// fillets of a thin web are 10 mm apart but on its two opposite faces.
std::vector<EdgeLine> suppressDuplicateLines(std::vector<EdgeLine> lines, const LineParams& params,
                                             const std::vector<Plane>* planes = nullptr);

}  // namespace seamline::edges
