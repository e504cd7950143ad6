#pragma once
// Helpers shared by the files that build scenes (scenes.cpp, part_scenes.cpp).
#include <Eigen/Core>

#include "sim/scenes.h"

namespace seamline::sim {

inline const Rgb kSteel{70, 72, 78};
inline const Rgb kDarkSteel{48, 50, 55};
inline const Rgb kTable{150, 140, 120};
// Weld metal: darker and bluer than the plate (oxide).
inline const Rgb kWeldMetal{58, 58, 70};

inline TrueEdge makeEdge(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& n0,
                         const Eigen::Vector3d& u0, const Eigen::Vector3d& n1, const Eigen::Vector3d& u1, bool seam,
                         JointKind joint = JointKind::Fillet) {
  TrueEdge e;
  e.p0 = p0;
  e.p1 = p1;
  e.n0 = n0.normalized();
  e.u0 = u0.normalized();
  e.n1 = n1.normalized();
  e.u1 = u1.normalized();
  e.concave = true;
  e.seam = seam;
  e.joint = joint;
  return e;
}

// Where an axis-aligned block stands on the table (z = 0): the concave edges of
// its four sides with the table top.
inline void addContactEdges(Scene& s, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  using V = Eigen::Vector3d;
  const V up(0, 0, 1);
  s.edges.push_back(makeEdge({lo.x(), hi.y(), 0}, {hi.x(), hi.y(), 0}, up, {0, 1, 0}, {0, 1, 0}, up, false));
  s.edges.push_back(makeEdge({lo.x(), lo.y(), 0}, {hi.x(), lo.y(), 0}, up, {0, -1, 0}, {0, -1, 0}, up, false));
  s.edges.push_back(makeEdge({hi.x(), lo.y(), 0}, {hi.x(), hi.y(), 0}, up, {1, 0, 0}, {1, 0, 0}, up, false));
  s.edges.push_back(makeEdge({lo.x(), lo.y(), 0}, {lo.x(), hi.y(), 0}, up, {-1, 0, 0}, {-1, 0, 0}, up, false));
}

// The scenes of real joints (part_scenes.cpp); `p` gives their plates and fit-up.
Scene buttJointScene(const SimParams& p);
Scene lapJointScene(const SimParams& p);
Scene bevelScene(const SimParams& p);
Scene tubePipeScene(const SimParams& p);
Scene tJointWallScene(const SimParams& p);

}  // namespace seamline::sim
