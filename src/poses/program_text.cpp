#include "poses/program_text.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <vector>

namespace seamline::poses::detail {

std::string format(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  std::vector<char> buf(static_cast<std::size_t>(n > 0 ? n : 0) + 1);
  std::vsnprintf(buf.data(), buf.size(), fmt, args);
  va_end(args);
  return std::string(buf.data(), static_cast<std::size_t>(n > 0 ? n : 0));
}

double tidy(double v, int decimals) { return std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v; }

std::size_t poseCount(const PoseSet& poses) {
  std::size_t n = 0;
  for (const SeamPoses& s : poses.seams) n += s.poses.size();
  return n;
}

std::string describeOptions(const PoseOptions& o, const char* head) {
  std::string s = format("%s %g deg, travel angle %g deg, step %g mm, standoff %g mm", head, o.work_angle_deg,
                         o.travel_angle_deg, o.step * 1000, o.standoff * 1000);
  if (o.retreat_standoff > 0) s += format(" (retreat %g mm)", o.retreat_standoff * 1000);
  return s;
}

std::string describePoses(const PoseSet& poses, const std::string& c, const std::string& what,
                          const std::string& frame_meaning) {
  std::string s = format("%s Seamline torch poses as %s: %zu seam(s), %zu poses.\n", c.c_str(), what.c_str(),
                         poses.seams.size(), poseCount(poses));
  if (!poses.source.empty()) s += c + " Source: " + poses.source + "\n";
  if (poses.frame == "robot") {
    s += c + " Frame: robot (the calibration's robot frame); " + frame_meaning + "\n";
  } else {
    // A program in camera coordinates moves the robot somewhere else entirely
    // unless the integrator has made the camera frame a work object on purpose.
    s += c + " Frame: " + poses.frame + ". WARNING: these are NOT robot coordinates unless the camera frame\n" + c +
         " is your work object; run seamline-cli poses with --calibration CALIB.yaml for the robot frame.\n";
  }
  s += c + " " + describeOptions(poses.options, "Work angle") + ".\n";
  for (const SeamPoses& seam : poses.seams)
    if (seam.settings != SeamSettings{poses.options, false})
      s += format("%s Seam %d: %s%s.\n", c.c_str(), seam.id, describeOptions(seam.settings.pose, "work angle").c_str(),
                  seam.settings.reverse ? ", reversed (from the line's end to its start)" : "");
  s += c + " Tool frame: z points from the torch into the joint, x along the travel direction, y = z x x.\n";
  return s;
}

}  // namespace seamline::poses::detail
