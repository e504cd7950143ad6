#include <cctype>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "calib/calibration_file.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/lines_file.h"
#include "core/output_set.h"
#include "poses/program_files.h"
#include "poses/robot_programs.h"
#include "poses/torch_clearance.h"
#include "poses/torch_poses.h"
#include "seam/path_file.h"
#include "seam/paths_file.h"

namespace seamline::cli {

namespace {

std::vector<OrientedPoint> samples(const std::vector<OrientedPoint>& points) {
  std::vector<OrientedPoint> out;
  for (const auto& p : points) out.push_back({p.position, p.tangent, p.normal});
  return out;
}

std::string firstLine(const std::string& text) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) return line;
  }
  return "";
}

bool isVersion(const std::string& line, const std::string& version) {
  return line == version || line.rfind(version + " ", 0) == 0;
}

// The input kind is its version line; each reader checks the rest.
poses::PoseSet computePoses(const std::string& file, const std::string& text, const poses::PoseOptions& options,
                            const SimilarityTransform* robot) {
  const std::string first = firstLine(text);
  if (first.empty()) throw Error("'" + file + "' is empty, not a seamline lines, path or paths file");
  try {
    if (isVersion(first, "# seamline lines v1"))
      return poses::posesForLines(parseLinesFile(text, file), options, robot);
    if (isVersion(first, "# seamline path v1")) {
      const seam::PathFile path = seam::parsePathFile(text, file);
      return poses::posesForPaths({{0, samples(path.points)}}, path.frame, options, robot);
    }
    if (isVersion(first, "# seamline paths v1")) {
      const seam::PathsFile paths = seam::parsePathsFile(text, file);
      std::vector<OrientedPath> seams;
      for (const auto& s : paths.seams) seams.push_back({s.id, samples(s.points)});
      return poses::posesForPaths(seams, paths.frame, options, robot);
    }
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.rfind("'" + file + "'", 0) == 0) throw;  // the reader named the file already
    throw Error("'" + file + "': " + what);
  }
  std::string shown = first.substr(0, 60);
  for (char& c : shown)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';  // a binary file's first bytes
  throw Error("'" + file + "' is not a seamline lines, path or paths file (its first line is '" + shown +
              "'; expected '# seamline lines v1', '# seamline path v1' or '# seamline paths v1')");
}

struct Options {
  std::string input, out, format = "poses", calibration, clearance, config;
  std::string source;
  bool has_source = false;  // --source given (it may be empty: no source line)
  poses::PoseOptions pose;
};

std::string mm(double m) {
  std::ostringstream o;
  o.precision(1);
  o << std::fixed << m * 1000 << " mm";
  return o.str();
}

// --clearance: every seam's torch against the cloud, in the input's own frame
// (the poses made without the calibration), each seam a line on stderr, a
// warning with the clearing angles where a pose comes too near.
void checkClearance(const Options& o, const std::string& text, const poses::PoseSet& set) {
  const TorchParams torch = loadConfigOption(o.config).torch;
  const PointCloud cloud = loadOneWithScaleOption(o.clearance, 0);
  const std::string cloud_frame = cloud.robot_frame ? "robot" : "sensor";
  if (cloud_frame != set.frame)
    throw Error("--clearance: the cloud '" + o.clearance + "' is in the " + cloud_frame +
                " frame and the seams in the " + set.frame + " frame; give the cloud they were detected in");
  const poses::ClearanceCloud index(cloud, poses::ClearanceCloud::voxelFor(torch.clearance));
  for (std::size_t i = 0; i < set.seams.size(); ++i) {
    const poses::PoseMaker remake = [&](double work, double travel) {
      poses::PoseOptions tried = o.pose;
      tried.work_angle_deg = work;
      tried.travel_angle_deg = travel;
      return computePoses(o.input, text, tried, nullptr).seams.at(i).poses;
    };
    const poses::SeamClearance c =
        poses::checkClearance(index, torch, set.seams[i].poses, o.pose.work_angle_deg, o.pose.travel_angle_deg, remake);
    const std::string seam = "clearance: seam " + std::to_string(set.seams[i].id) + ": nearest " +
                             (std::isinf(c.nearest) ? "beyond " + mm(c.reach) : mm(c.nearest));
    if (c.flagged.empty()) {
      std::cerr << "seamline-cli: " << seam << "\n";
      continue;
    }
    std::cerr << "seamline-cli: warning: " << seam << "; " << c.flagged.size() << " of " << set.seams[i].poses.size()
              << " poses nearer than " << mm(torch.clearance) << "; ";
    if (c.suggested)
      std::cerr << "clears at --work-angle " << c.work_angle_deg << " --travel-angle " << c.travel_angle_deg
                << " (nearest " << mm(c.suggested_nearest) << ")\n";
    else
      std::cerr << "no work and travel angle within torch.work_limits and torch.travel_limits clears it\n";
  }
}

int run(const Options& o) {
  OutputSet outputs;
  outputs.addInput(o.input);
  if (!o.calibration.empty()) outputs.addInput(o.calibration);
  const std::size_t programOut = outputs.addFile(o.out, "-o");
  const std::optional<poses::ProgramFormat> format = poses::programFormatFromName(o.format);
  if (!format) throw UsageError("--format must be poses, rapid, urscript or csv, got '" + o.format + "'");
  // The flags' validators hold the engine's ranges; this stays as the engine's own check.
  poses::validatePoseOptions(o.pose);

  if (!o.clearance.empty()) outputs.addInput(o.clearance);
  if (!o.config.empty()) outputs.addInput(o.config);

  std::optional<calib::CalibrationFile> calibration;
  if (!o.calibration.empty()) calibration = calib::readCalibrationFile(o.calibration);
  const std::string text = readTextFile(o.input);
  poses::PoseSet set = computePoses(o.input, text, o.pose, calibration ? &calibration->transform : nullptr);
  // Checked first: a refused cloud writes nothing.
  if (!o.clearance.empty()) checkClearance(o, text, calibration ? computePoses(o.input, text, o.pose, nullptr) : set);
  set.source = o.has_source ? o.source : o.input;
  const poses::ProgramOptions program;
  outputs.write(programOut, poses::formatProgram(set, *format, program));
  outputs.commit();

  for (const auto& w : set.warnings) std::cerr << "seamline-cli: warning: " << w << "\n";
  if (const std::string w = poses::frameWarning(set, *format); !w.empty())
    std::cerr << "seamline-cli: warning: " << w << "; use --calibration CALIB.yaml\n";
  std::cout << "seamline-cli: " << poses::poseCountSummary(set) << "; wrote " << o.out << " (" << o.format
            << ", frame: " << set.frame << ")\n";
  return 0;
}

}  // namespace

Command addPoses(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand(
      "poses", "Torch poses along the seams of a lines, path or paths file, and robot programs from them.");
  c->add_option(
       "LINES.txt|PATH.txt|PATHS.txt", o->input,
       "the seams: a lines file with its normals columns, a path file or a paths file (told by the version line)")
      ->required();
  c->add_option("-o", o->out, "the poses file or program to write")->required()->type_name("OUT");
  c->add_option("--format", o->format, "poses (the poses file), rapid (ABB RAPID), urscript (Universal Robots), csv")
      ->check(CLI::IsMember({"poses", "rapid", "urscript", "csv"}))
      ->capture_default_str();
  c->add_option(
       "--work-angle", o->pose.work_angle_deg,
       "tilt from the bisector of the two planes (lines, + toward plane 0) or from the normal (paths), degrees")
      ->check(numberBetween(-90, 90, "deg"))
      ->type_name("DEG")
      ->capture_default_str();
  c->add_option("--travel-angle", o->pose.travel_angle_deg, "tilt about tool y, + = push, degrees")
      ->check(numberBetween(-90, 90, "deg"))
      ->type_name("DEG")
      ->capture_default_str();
  c->add_option("--step", o->pose.step, "weld poses at most this far apart, m (one at each end)")
      ->check(numberAbove(0, 10, "m"))
      ->type_name("M")
      ->capture_default_str();
  c->add_option("--standoff", o->pose.standoff, "approach and retreat this far back along the torch, m")
      ->check(numberAbove(0, 10, "m"))
      ->type_name("M")
      ->capture_default_str();
  c->add_option("--source", o->source,
                "where the seams came from, for the outputs' headers (default: the input file; \"\" for none)")
      ->type_name("TEXT")
      ->each([o](const std::string&) { o->has_source = true; });
  c->add_option("--calibration", o->calibration, "calibration YAML: poses in the robot frame")->type_name("F");
  c->add_option("--clearance", o->clearance,
                "check how near the torch comes to this cloud (the seams' own) at every pose; a warning with the "
                "clearing angles where it is nearer than torch.clearance")
      ->type_name("CLOUD");
  c->add_option("--config", o->config, "YAML over config/default.yaml (the torch: section, for --clearance)")
      ->type_name("F");
  return [o] { return run(*o); };
}

}  // namespace seamline::cli
