#pragma once
// Helpers the program writers share (internal to seamline_poses).
#include <string>

#include "poses/torch_poses.h"

namespace seamline::poses::detail {

// printf into a std::string; every number the programs write goes through it.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// "<head> 10 deg, travel angle 0 deg, step 10 mm, standoff 50 mm[ (retreat 80 mm)]".
std::string describeOptions(const PoseOptions& options, const char* head);

// The header lines that describe where the poses came from, in `comment` style
// ("!" for RAPID, "#" for URScript): counts, source, frame, angles, step, standoff,
// and each seam whose own settings differ from the set's.
std::string describePoses(const PoseSet& poses, const std::string& comment, const std::string& what,
                          const std::string& frame_meaning);

// v, or 0 when it would print as "-0.000" with `decimals` decimals: the sign of
// a rounding residue is noise that makes two equal files differ.
double tidy(double v, int decimals);

std::size_t poseCount(const PoseSet& poses);

}  // namespace seamline::poses::detail
