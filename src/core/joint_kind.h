#pragma once
// The kinds of weld joint a seam is classified as (the edge report's `joint`),
// shared by the engine and the simulator's truth.
#include <array>

#include "core/config.h"

namespace seamline {

// fillet: a T joint (one part stands on another that goes on past it);
// inside_corner: the seam runs into a box's inside corner (three concave planes);
// outside_corner: a convex edge; lap: one plate on another (a step);
// butt: two plates side by side in one plane; groove: bevelled plates (V or half V).
enum class JointKind { Fillet, InsideCorner, OutsideCorner, Lap, Butt, Groove };

template <> struct EnumNames<JointKind> {
  static constexpr std::array<const char*, 6> names{"fillet", "inside_corner", "outside_corner",
                                                    "lap",    "butt",          "groove"};
};

}  // namespace seamline
