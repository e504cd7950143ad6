#pragma once
// A seam as the torch follows it: points in travel order, each with the unit
// tangent (the direction of travel) and the unit normal of the surface the torch
// faces (towards free space: the sensor's side of a marked surface, the bisector
// of a plate's and a pipe's normals on a pipe-to-plate curve). Colour seams,
// curved edge seams, the operator's path edits and the torch poses all use it.
#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace seamline {

struct OrientedPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitX();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  bool operator==(const OrientedPoint& o) const {
    return position == o.position && tangent == o.tangent && normal == o.normal;
  }
};

struct OrientedPath {
  // {id, points} reads as before; a path without a name has none. (Implicit:
  // {id, points} is how the engine and the tests spell a path.)
  OrientedPath(int id_ = 0, std::vector<OrientedPoint> points_ = {}, std::string name_ = {})
      : id(id_), points(std::move(points_)), name(std::move(name_)) {}
  int id = 0;
  std::vector<OrientedPoint> points;  // in travel order
  std::string name;                   // the operator's, or empty
  // What the seam is: "circle" or "ellipse" for a curved edge seam (pipe to
  // plate), empty for a colour seam's path. The files of paths do not carry it.
  std::string kind;
  // The operator's: only kept paths are exported and welded.
  bool kept = true;
  bool operator==(const OrientedPath& o) const {
    return id == o.id && points == o.points && name == o.name && kind == o.kind && kept == o.kept;
  }
};

// The length of the polyline through the points (m): what the torch travels, and
// the one length every report and panel gives for a path.
double pathLength(const std::vector<OrientedPoint>& points);

}  // namespace seamline
