#pragma once
// Degrees to radians, shared so that every source file does not define its own
// (the programs are compiled in batches: CMakeLists.txt, SEAMLINE_UNITY_BUILD).
#include <cmath>

namespace seamline {

inline constexpr double kDeg = M_PI / 180.0;  // one degree in radians

}  // namespace seamline
