#include "poses/poses_file.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/text_rows.h"
#include "poses/program_text.h"

namespace seamline::poses {

namespace {
const std::string kVersion = "# seamline poses v1";
using detail::tidy;

std::string optionsComment(const PoseOptions& o) {
  std::string s = detail::format("work_angle_deg: %g travel_angle_deg: %g step: %g standoff: %g", o.work_angle_deg,
                                 o.travel_angle_deg, o.step, o.standoff);
  if (o.retreat_standoff > 0) s += detail::format(" retreat_standoff: %g", o.retreat_standoff);
  return s;
}
}  // namespace

std::string formatPosesFile(const PoseSet& set) {
  std::ostringstream s;
  s << kVersion << "\n# frame: " << set.frame << "\n";
  if (!set.source.empty()) s << "# source: " << set.source << "\n";
  char buf[320];
  s << "# " << optionsComment(set.options) << "\n";
  for (const SeamPoses& seam : set.seams)
    if (seam.settings != SeamSettings{set.options, false})
      s << "# seam " << seam.id << ": " << optionsComment(seam.settings.pose)
        << (seam.settings.reverse ? " reverse: true" : "") << "\n";
  s << "# columns: seam x y z qw qx qy qz kind\n";
  for (const SeamPoses& seam : set.seams) {
    for (const Pose& p : seam.poses) {
      const Eigen::Quaterniond& q = p.orientation;
      // Nine decimals keep the quaternion unit to 1e-9, so readers that insist
      // on a normalised quaternion (robot controllers) accept it as written.
      std::snprintf(buf, sizeof buf, "%d %.6f %.6f %.6f %.9f %.9f %.9f %.9f %s\n", seam.id, tidy(p.position.x(), 6),
                    tidy(p.position.y(), 6), tidy(p.position.z(), 6), tidy(q.w(), 9), tidy(q.x(), 9), tidy(q.y(), 9),
                    tidy(q.z(), 9), poseKindName(p.kind));
      s << buf;
    }
  }
  return s.str();
}

void writePosesFile(const PoseSet& poses, const std::string& path) {
  const std::string text = formatPosesFile(poses);
  writeFileAtomically(path, [&](std::ostream& o) { o << text; });
}

PoseSet parsePosesFile(const std::string& text, const std::string& name) {
  // Eight numbers, then the pose's kind (a word).
  const TextRows rows = parseTextRows(text, name, TextFormat{kVersion, "poses", 8});
  PoseSet set;
  if (const std::string frame = rows.comment("# frame:"); !frame.empty()) set.frame = frame;
  set.source = rows.comment("# source:");
  std::set<int> finished;
  for (const TextRow& row : rows.rows) {
    const std::string where = row.where(name);
    const auto& tok = row.tokens;
    if (tok.size() != 9)
      throw Error(where + ": a poses row needs 9 fields (seam x y z qw qx qy qz kind), got " +
                  std::to_string(tok.size()));
    const std::vector<double>& v = row.values;
    for (int i = 0; i < 8; ++i)
      if (!std::isfinite(v[i])) throw Error(where + ": '" + tok[i] + "' is not a number");
    if (v[0] != std::floor(v[0]) || std::abs(v[0]) > 2e9) throw Error(where + ": the seam must be a whole number");
    Pose p;
    if (tok[8] == "approach")
      p.kind = PoseKind::approach;
    else if (tok[8] == "weld")
      p.kind = PoseKind::weld;
    else if (tok[8] == "retreat")
      p.kind = PoseKind::retreat;
    else
      throw Error(where + ": kind must be approach, weld or retreat, got '" + tok[8] + "'");
    p.position = {v[1], v[2], v[3]};
    Eigen::Quaterniond q(v[4], v[5], v[6], v[7]);
    if (std::abs(q.norm() - 1) > 1e-4)
      throw Error(where + ": the quaternion is not of unit length (" + std::to_string(q.norm()) + ")");
    p.orientation = q.normalized();
    const int id = static_cast<int>(v[0]);
    if (set.seams.empty() || set.seams.back().id != id) {
      if (!set.seams.empty()) finished.insert(set.seams.back().id);
      if (finished.count(id)) throw Error(where + ": the rows of seam " + std::to_string(id) + " are not consecutive");
      set.seams.push_back(SeamPoses{id, 0.0, {}, {}});
    }
    SeamPoses& seam = set.seams.back();
    if (p.kind == PoseKind::weld && !seam.poses.empty() && seam.poses.back().kind == PoseKind::weld)
      seam.length += (p.position - seam.poses.back().position).norm();
    seam.poses.push_back(p);
  }
  return set;
}

PoseSet readPosesFile(const std::string& path) { return parsePosesFile(readTextFile(path), path); }

}  // namespace seamline::poses
