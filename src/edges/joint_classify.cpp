#include "edges/joint_classify.h"
#include "core/angles.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace seamline::edges {

namespace {

struct Context {
  const std::vector<EdgeLine>& lines;
  std::map<int, const Plane*> byId;
  const ClassifyParams& p;
  int support = -1;  // the background (three times the area of any other plane): no plate
};

// Planes that share a convex line with plane `id`.
std::vector<const Plane*> convexNeighbours(const Context& c, int id) {
  std::vector<const Plane*> out;
  for (const auto& l : c.lines) {
    if (l.concave || l.joint == JointKind::Butt || l.joint == JointKind::Lap) continue;
    if (l.planes[0] == id)
      out.push_back(c.byId.at(l.planes[1]));
    else if (l.planes[1] == id)
      out.push_back(c.byId.at(l.planes[0]));
  }
  return out;
}

bool isGroove(const Context& c, const Plane& a, const Plane& b) {
  const Eigen::Vector3d bisector = (a.model.normal + b.model.normal).normalized();
  auto bevel = [&](const Plane& p) {
    for (const Plane* q : convexNeighbours(c, p.id))
      if (q->model.normal.dot(bisector) > std::cos(30 * kDeg)) return true;
    return false;
  };
  return bevel(a) && bevel(b);
}

// `edge` is a plate's edge face standing on `lower`: its convex neighbour is
// the plate's top, parallel to `lower` and a plate's thickness in front of it.
bool isLapEdge(const Context& c, const Plane& edge, const Plane& lower) {
  if (lower.id == c.support) return false;
  for (const Plane* top : convexNeighbours(c, edge.id)) {
    if (top->model.normal.dot(lower.model.normal) < std::cos(10 * kDeg)) continue;
    const double step = lower.model.signedDistance(top->centroid);
    if (step > c.p.lap_min_step && step <= c.p.lap_max_step + c.p.threshold) return true;
  }
  return false;
}

bool inInsideCorner(const Context& c, const EdgeLine& l, const std::vector<Corner>& corners) {
  auto concavePair = [&](int i, int j) {
    for (const auto& m : c.lines)
      if (((m.planes[0] == i && m.planes[1] == j) || (m.planes[0] == j && m.planes[1] == i)) && m.concave) return true;
    return false;
  };
  for (const Corner& k : corners) {
    auto in = [&](int id) { return k.planes[0] == id || k.planes[1] == id || k.planes[2] == id; };
    if (!in(l.planes[0]) || !in(l.planes[1])) continue;
    if (concavePair(k.planes[0], k.planes[1]) && concavePair(k.planes[1], k.planes[2]) &&
        concavePair(k.planes[0], k.planes[2]))
      return true;
  }
  return false;
}

double confidenceOf(const Context& c, const EdgeLine& l, const Plane& a, const Plane& b) {
  const double sides = (a.oriented_by_viewpoint ? 1.0 : 0.5) * (b.oriented_by_viewpoint ? 1.0 : 0.5);
  const double rms = std::max(a.rms, b.rms);
  const double fit = std::clamp(1.5 - rms / c.p.threshold, 0.0, 1.0);
  const double support = std::min(1.0, double(l.support) / (2.0 * std::max(1, c.p.min_points)));
  return std::clamp(l.coverage, 0.0, 1.0) * sides * fit * support;
}

}  // namespace

void classifyJoints(std::vector<EdgeLine>& lines, const std::vector<Plane>& planes, const std::vector<Corner>& corners,
                    const ClassifyParams& p) {
  Context c{lines, {}, p};
  for (const auto& pl : planes) {
    c.byId[pl.id] = &pl;
    bool dominates = true;
    for (const auto& q : planes) dominates = dominates && (&q == &pl || pl.area >= 3 * q.area);
    if (dominates) c.support = pl.id;
  }
  std::vector<JointKind> kinds;
  for (const auto& l : lines) {
    const Plane& a = *c.byId.at(l.planes[0]);
    const Plane& b = *c.byId.at(l.planes[1]);
    JointKind k = l.joint;
    if (k != JointKind::Butt && k != JointKind::Lap) {
      if (!l.concave)
        k = JointKind::OutsideCorner;
      else if (isGroove(c, a, b))
        k = JointKind::Groove;
      else if (isLapEdge(c, a, b) || isLapEdge(c, b, a))
        k = JointKind::Lap;
      else if (inInsideCorner(c, l, corners))
        k = JointKind::InsideCorner;
      else
        k = JointKind::Fillet;
    }
    kinds.push_back(k);
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    lines[i].joint = kinds[i];
    lines[i].confidence = confidenceOf(c, lines[i], *c.byId.at(lines[i].planes[0]), *c.byId.at(lines[i].planes[1]));
  }
}

}  // namespace seamline::edges
