#pragma once
// Qt text from the engine's std::string, shared by the workbench's source files.
#include <QString>
#include <string>

#include <Eigen/Core>

namespace seamline::app {

inline QString qs(const std::string& s) { return QString::fromStdString(s); }

// A point in millimetres, "x, y, z" with one decimal (the tables and the inspector).
inline QString mmPoint(const Eigen::Vector3d& p) {
  return QString("%1, %2, %3").arg(p.x() * 1000, 0, 'f', 1).arg(p.y() * 1000, 0, 'f', 1).arg(p.z() * 1000, 0, 'f', 1);
}

}  // namespace seamline::app
