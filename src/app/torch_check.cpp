#include "app/torch_check.h"

#include <functional>

#include "app/seam_paths.h"
#include "core/errors.h"
#include "core/progress.h"
#include "edit/path_ops.h"
#include "poses/program_files.h"
#include "poses/torch_poses.h"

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

// A kept seam's poses at any angles: a line as the lines file writes it, a path
// as it is (the cloud's frame).
using SeamPoseMaker = std::function<std::vector<poses::Pose>(const poses::SeamSettings&)>;

SeamPoseMaker lineMaker(const edit::LineSet& lines, int uid, const poses::PoseOptions& defaults) {
  const LinesFile one = oneLine(lines, uid);
  return [one, defaults](const poses::SeamSettings& s) { return posesOf(one, s, defaults); };
}

SeamPoseMaker pathMaker(const OrientedPath& path) {
  return [path](const poses::SeamSettings& s) {
    const OrientedPath travelled = s.reverse ? edit::reversePath(path) : path;
    return poses::posesForPaths({travelled}, "sensor", s.pose).seams.at(0).poses;
  };
}

// The kept seams, each with its uid and how its poses are made (null: a line
// drawn by hand, with `why`).
struct KeptSeam {
  int uid;
  SeamPoseMaker make;
  std::string why;
};

std::vector<KeptSeam> keptSeams(const edit::LineSet& lines, const std::vector<OrientedPath>& paths,
                                const WeldSettings& weld) {
  std::vector<KeptSeam> out;
  for (const auto& l : lines.lines()) {
    if (!l.kept) continue;
    if (l.drawn()) {
      out.push_back({l.uid, nullptr, "drawn by hand: no planes to aim the torch between"});
      continue;
    }
    try {
      out.push_back({l.uid, lineMaker(lines, l.uid, weld.defaults), {}});
    } catch (const Error& e) {
      out.push_back({l.uid, nullptr, e.what()});
    }
  }
  for (const auto& p : paths)
    if (p.kept) out.push_back({pathSeamKey(p.id), pathMaker(p), {}});
  return out;
}

SeamTorch seamTorch(const KeptSeam& k, const WeldSettings& weld) {
  SeamTorch s;
  s.uid = k.uid;
  s.error = k.why;
  if (!k.make) return s;
  try {
    s.poses = k.make(weld.forSeam(k.uid));
  } catch (const Error& e) {
    s.error = e.what();
  }
  return s;
}

}  // namespace

TorchCheck torchPoses(const edit::LineSet& lines, const std::vector<OrientedPath>& paths, const WeldSettings& weld) {
  TorchCheck out;
  for (const KeptSeam& k : keptSeams(lines, paths, weld)) out.seams.push_back(seamTorch(k, weld));
  return out;
}

TorchCheck checkTorchClearance(const PointCloud& cloud, const edit::LineSet& lines,
                               const std::vector<OrientedPath>& paths, const WeldSettings& weld,
                               const TorchParams& torch, Progress* progress) {
  poses::validateTorch(torch);
  TorchCheck out;
  out.clearance = torch.clearance;
  if (progress) progress->report(0.05, "torch clearance: indexing the cloud");
  const poses::ClearanceCloud index(cloud, poses::ClearanceCloud::voxelFor(torch.clearance));
  const std::vector<KeptSeam> kept = keptSeams(lines, paths, weld);
  std::size_t done = 0;
  for (const KeptSeam& k : kept) {
    if (progress) progress->report(0.1 + 0.9 * double(done++) / double(kept.size()), "torch clearance");
    SeamTorch s = seamTorch(k, weld);
    if (!s.poses.empty()) {
      const poses::SeamSettings own = weld.forSeam(s.uid);
      const poses::PoseMaker remake = [&](double work, double travel) {
        poses::SeamSettings tried = own;
        tried.pose.work_angle_deg = work;
        tried.pose.travel_angle_deg = travel;
        return k.make(tried);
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
