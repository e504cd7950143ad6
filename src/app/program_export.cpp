#include "app/program_export.h"

#include <QFileInfo>

#include <algorithm>

#include "app/seam_paths.h"
#include "app/session.h"
#include "core/errors.h"
#include "edit/line_set.h"
#include "edit/path_ops.h"
#include "poses/program_files.h"
#include "seam/paths_file.h"

namespace seamline::app {

namespace {

// The kept lines in the request's order: those it names first, in its order,
// then any other kept line in the session's.
std::vector<const edit::EditableLine*> orderedKept(const edit::LineSet& lines, const std::vector<int>& order) {
  std::vector<const edit::EditableLine*> out;
  for (int uid : order) {
    const edit::EditableLine* l = lines.find(uid);
    if (l && l->kept && std::find(out.begin(), out.end(), l) == out.end()) out.push_back(l);
  }
  for (const auto& l : lines.lines())
    if (l.kept && std::find(out.begin(), out.end(), &l) == out.end()) out.push_back(&l);
  return out;
}

}  // namespace

std::string programSource(const Session& session) {
  if (!session.filePath().isEmpty()) return session.filePath().toStdString();
  std::string s;
  for (const auto& c : session.sources()) s += (s.empty() ? "" : " + ") + c.path.toStdString();
  return s;
}

namespace {

// The kept paths' poses, numbered from `first_id` on in the document's order,
// each with its own settings (the defaults unless set), from the paths as a
// paths file writes them: what seamline-cli poses reads from File > Export paths.
std::vector<poses::SeamPoses> pathSeamPoses(const Session& session, const SimilarityTransform* robot, int first_id,
                                            std::vector<std::string>* warnings) {
  seam::PathsFile file;
  file.frame = robot ? "robot" : "sensor";
  file.seams = keptPathsForExport(session.paths(), robot);
  if (file.seams.empty()) return {};
  const seam::PathsFile written = seam::parsePathsFile(seam::formatPathsFile(file), "the paths");
  std::vector<int> documentIds;
  for (const auto& p : session.paths())
    if (p.kept) documentIds.push_back(p.id);
  // Every kept path has rows (the session refuses a path of fewer than 2 samples).
  if (written.seams.size() != documentIds.size())
    throw Error("a kept path has no samples; delete it or drop it (uncheck its Keep)");
  std::vector<poses::SeamPoses> out;
  for (std::size_t i = 0; i < written.seams.size(); ++i) {
    const OrientedPath& p = *findPath(session.paths(), documentIds[i]);
    const poses::SeamSettings settings = session.weld().forSeam(pathSeamKey(p.id));
    OrientedPath seam{first_id + static_cast<int>(i), written.seams[i].points};
    if (settings.reverse) seam = edit::reversePath(seam);
    try {
      poses::PoseSet one = poses::posesForPaths({seam}, written.frame, settings.pose);
      one.seams.front().settings = settings;
      out.push_back(std::move(one.seams.front()));
      warnings->insert(warnings->end(), one.warnings.begin(), one.warnings.end());
    } catch (const Error& e) {
      throw Error("path " + pathLabel(p) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace

poses::PoseSet programPoses(const Session& session, const ProgramRequest& request) {
  const std::vector<const edit::EditableLine*> kept = orderedKept(session.lines(), request.order);
  const bool anyPath =
      std::any_of(session.paths().begin(), session.paths().end(), [](const OrientedPath& p) { return p.kept; });
  if (kept.empty() && !anyPath)
    throw Error(session.lines().empty() && session.paths().empty()
                    ? "there are no seams to write a program for (none detected)"
                    : "no seam is kept, so there is nothing to weld: the detection found only convex edges, or Keep "
                      "is unchecked for every seam in the lines table");
  if (request.robot_frame && !session.calibration() && !session.cloudInRobotFrame())
    throw Error(
        "the robot frame needs a calibration, and none is applied in this session (File > Load calibration, "
        "or compute one with Tools > Calibration); export in the sensor frame or apply one first");
  for (const edit::EditableLine* l : kept)
    if (l->drawn())
      throw Error("line " + edit::lineLabel(l->uid) +
                  " was drawn by hand and has no planes, so there is no joint to aim the torch into; uncheck its "
                  "Keep to leave it out of the program");
  const std::optional<SimilarityTransform> transform = session.exportTransform(request.robot_frame);
  const SimilarityTransform* robot = transform ? &*transform : nullptr;
  poses::PoseSet set;
  set.options = session.weld().defaults;
  set.frame = robot ? "robot" : "sensor";
  if (!kept.empty()) {
    // The lines file of exactly the kept lines (its ids are theirs: 0, 1, ... in
    // the session's order, as File > Export lines numbers them), then put in the
    // table's order.
    const LinesFile all = edit::toLinesFile(session.lines(), edit::LineChoice::Kept, {}, robot);
    std::vector<int> keptUids;
    for (const auto& l : session.lines().lines())
      if (l.kept) keptUids.push_back(l.uid);
    LinesFile file;
    file.frame = all.frame;
    std::vector<poses::SeamSettings> settings;
    for (const edit::EditableLine* l : kept) {
      const auto at = std::find(keptUids.begin(), keptUids.end(), l->uid) - keptUids.begin();
      file.lines.push_back(all.lines[static_cast<std::size_t>(at)]);
      settings.push_back(session.weld().forSeam(l->uid));
    }
    set = poses::posesForLines(poses::asWrittenToLinesFile(file), settings, session.weld().defaults);
  }
  // The paths after the lines, numbered on from the lines' ids.
  for (auto& seam : pathSeamPoses(session, robot, static_cast<int>(kept.size()), &set.warnings))
    set.seams.push_back(std::move(seam));
  set.source = programSource(session);
  return set;
}

ProgramWritten writeProgramFile(const Session& session, const ProgramRequest& request) {
  if (request.path.trimmed().isEmpty()) throw Error("no file name was given for the program");
  if (QFileInfo(request.path).isDir()) throw Error("'" + request.path.toStdString() + "' is a folder, not a file");
  const poses::PoseSet set = programPoses(session, request);
  poses::writeProgram(set, request.format, session.weld().program, request.path.toStdString());
  ProgramWritten w;
  w.summary = poses::poseCountSummary(set);
  w.frame = set.frame;
  w.warnings = set.warnings;
  if (const std::string f = poses::frameWarning(set, request.format); !f.empty())
    w.warnings.push_back(f + "; apply a calibration and export in the robot frame");
  return w;
}

}  // namespace seamline::app
