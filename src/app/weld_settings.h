#pragma once
// How the seams are welded, as the operator set it in the Poses panel: torch
// defaults for every seam, the settings of the seams that have their own (by
// line uid), and the names and speeds the RAPID and URScript writers use. Part
// of the session (its file's "weld" object); changed only by undo commands.
#include <map>

#include "poses/robot_programs.h"
#include "poses/torch_poses.h"

namespace seamline::app {

struct WeldSettings {
  poses::PoseOptions defaults;               // every seam without settings of its own
  std::map<int, poses::SeamSettings> seams;  // line uid -> its own settings
  poses::ProgramOptions program;             // tool, work object, speeds, zone (blend)

  // The seam's own settings, or the defaults (forward).
  poses::SeamSettings forSeam(int uid) const {
    const auto it = seams.find(uid);
    return it != seams.end() ? it->second : poses::SeamSettings{defaults, false};
  }
  bool hasOwn(int uid) const { return seams.count(uid) > 0; }
  bool operator==(const WeldSettings& o) const;
  bool operator!=(const WeldSettings& o) const { return !(*this == o); }
};

inline bool WeldSettings::operator==(const WeldSettings& o) const {
  return defaults == o.defaults && seams == o.seams && program == o.program;
}

}  // namespace seamline::app
