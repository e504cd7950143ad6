#include "app/torch_check.h"

#include "core/errors.h"
#include "core/progress.h"
#include "poses/program_files.h"

namespace seamline::app {

namespace {

// One kept line as the lines file writes it, in the cloud's frame.
LinesFile oneLine(const edit::LineSet& lines, int uid) {
  const LinesFile file = edit::toLinesFile(lines, edit::LineChoice::Selected, {uid}, nullptr);
  return poses::asWrittenToLinesFile(file);
}

std::vector<poses::Pose> posesOf(const LinesFile& line, const poses::SeamSettings& settings,
                                 const poses::PoseOptions& defaults) {
  return poses::posesForLines(line, {settings}, defaults).seams.at(0).poses;
}

}  // namespace

const SeamTorch* TorchCheck::find(int uid) const {
  for (const auto& s : seams)
    if (s.uid == uid) return &s;
  return nullptr;
}

bool TorchCheck::checked() const {
  for (const auto& s : seams)
    if (!s.poses.empty() && !s.checked) return false;
  return !seams.empty();
}

namespace {

// The kept line's poses; `line` (when given) gets the line as the poses were made from it.
SeamTorch seamTorch(const edit::LineSet& lines, const edit::EditableLine& l, const WeldSettings& weld,
                    LinesFile* line = nullptr) {
  SeamTorch s;
  s.uid = l.uid;
  if (l.drawn()) {
    s.error = "drawn by hand: no planes to aim the torch between";
    return s;
  }
  try {
    LinesFile one = oneLine(lines, l.uid);
    s.poses = posesOf(one, weld.forSeam(l.uid), weld.defaults);
    if (line) *line = std::move(one);
  } catch (const Error& e) {
    s.error = e.what();
  }
  return s;
}

}  // namespace

TorchCheck torchPoses(const edit::LineSet& lines, const WeldSettings& weld) {
  TorchCheck out;
  for (const auto& l : lines.lines())
    if (l.kept) out.seams.push_back(seamTorch(lines, l, weld));
  return out;
}

TorchCheck checkTorchClearance(const PointCloud& cloud, const edit::LineSet& lines, const WeldSettings& weld,
                               const TorchParams& torch, Progress* progress) {
  poses::validateTorch(torch);
  TorchCheck out;
  out.clearance = torch.clearance;
  if (progress) progress->report(0.05, "torch clearance: indexing the cloud");
  const poses::ClearanceCloud index(cloud, poses::ClearanceCloud::voxelFor(torch.clearance));
  std::size_t kept = 0, done = 0;
  for (const auto& l : lines.lines()) kept += l.kept;
  for (const auto& l : lines.lines()) {
    if (!l.kept) continue;
    if (progress) progress->report(0.1 + 0.9 * double(done++) / double(kept), "torch clearance");
    LinesFile line;
    SeamTorch s = seamTorch(lines, l, weld, &line);
    if (!s.poses.empty()) {
      const poses::SeamSettings own = weld.forSeam(s.uid);
      const poses::PoseMaker remake = [&](double work, double travel) {
        poses::SeamSettings tried = own;
        tried.pose.work_angle_deg = work;
        tried.pose.travel_angle_deg = travel;
        return posesOf(line, tried, weld.defaults);
      };
      s.clearance =
          poses::checkClearance(index, torch, s.poses, own.pose.work_angle_deg, own.pose.travel_angle_deg, remake);
      s.checked = true;
    }
    out.seams.push_back(std::move(s));
  }
  return out;
}

poses::SeamSettings suggestedSettings(const WeldSettings& weld, const SeamTorch& seam) {
  poses::SeamSettings s = weld.forSeam(seam.uid);
  s.pose.work_angle_deg = seam.clearance.work_angle_deg;
  s.pose.travel_angle_deg = seam.clearance.travel_angle_deg;
  return s;
}

}  // namespace seamline::app
