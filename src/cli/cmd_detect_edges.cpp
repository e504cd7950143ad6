#include <iostream>
#include <memory>
#include <optional>

#include "calib/calibration_file.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/run_progress.h"
#include "core/cloud_checks.h"
#include "core/cloud_io.h"
#include "core/cloud_loading.h"
#include "core/errors.h"
#include "core/output_set.h"
#include "core/stage_timer.h"
#include "edges/edge_pipeline.h"
#include "edges/edge_report.h"
#include "edges/passthrough.h"
#include "seam/paths_file.h"

namespace seamline::cli {

namespace {

struct Options {
  std::vector<std::string> clouds;
  std::string out, config, calibration, json, curves;
  double scale = 1.0;
  CLI::Option* scaleOption = nullptr;
};

int run(const Options& o) {
  // Every output path is checked before anything is loaded or computed.
  OutputSet outputs;
  for (const auto& c : o.clouds) outputs.addInput(c);
  if (!o.config.empty()) outputs.addInput(o.config);
  if (!o.calibration.empty()) outputs.addInput(o.calibration);
  const std::size_t linesOut = outputs.addFile(o.out, "-o");
  const std::size_t jsonOut = o.json.empty() ? 0 : outputs.addFile(o.json, "--json");
  const std::size_t curvesOut = o.curves.empty() ? 0 : outputs.addFile(o.curves, "--curves");

  const Config config = loadConfigOption(o.config);
  std::optional<calib::CalibrationFile> calibration;
  if (!o.calibration.empty()) calibration = calib::readCalibrationFile(o.calibration);
  RunProgress run;
  StageTimer timer;
  // The workbench's policy too (core/cloud_loading.h): metres or --scale, and a
  // warning for views of one part that were not registered into one frame.
  const PointCloud cloud = [&] {
    run.stage("loading");
    RunProgress::Interruptible nothingWrittenYet;
    LoadedClouds loaded = loadWithScaleOption(o.clouds, o.scaleOption->count() ? o.scale : 0.0, run.progress());
    for (const auto& w : loaded.warnings) std::cerr << "seamline-cli: warning: " << w << "\n";
    return std::move(loaded.cloud);
  }();
  const std::optional<SimilarityTransform> toRobot =
      robotFrameMap(cloud, o.clouds.front(), calibration ? &calibration->transform : nullptr);
  const SimilarityTransform* robot = toRobot ? &*toRobot : nullptr;
  const double loadMs = timer.lap("load");
  const edges::EdgeResult result = edges::runEdgePipeline(cloud, config.edges, run.progress());
  const LinesFile lines = edges::toLinesFile(result, robot);
  outputs.write(linesOut, formatLinesFile(lines));
  if (!o.json.empty()) outputs.write(jsonOut, edges::edgeReportJson(result, cloud, robot, {{"load", loadMs}}));
  if (!o.curves.empty()) {
    seam::PathsFile paths;
    paths.frame = lines.frame;
    for (const auto& c : edges::curvePaths(result, robot)) {
      OrientedPath sp;
      sp.id = c.id;
      for (const auto& q : c.points) sp.points.push_back({q.position, q.tangent, q.normal});
      paths.seams.push_back(std::move(sp));
    }
    outputs.write(curvesOut, seam::formatPathsFile(paths));
  }
  run.checkCancelled();
  outputs.commit();
  run.finish();

  // The measured scale is log, not result: stdout keeps the one summary line that
  // scripts read (progress and warnings go to stderr too).
  std::cerr << "seamline-cli: " << edges::describeScale(result) << "\n";
  for (const auto& p : result.planes)
    if (!p.oriented_by_viewpoint)
      std::cerr << "seamline-cli: warning: plane " << p.id
                << ": its free-space side is a guess (concave/convex of its lines may be wrong); set "
                   "viewpoint.from_file: false and viewpoint.position to the sensor's position\n";
  int concave = 0;
  for (const auto& l : result.lines) concave += l.concave;
  std::cout << "seamline-cli: " << cloud.size() << " points, " << result.planes.size() << " planes, "
            << result.lines.size() << " lines (" << concave << " concave), " << result.corners.size() << " corners, "
            << result.cylinders.size() << " cylinders, " << result.curves.size() << " curves in "
            << static_cast<int>(result.total_ms + 0.5) << " ms; wrote " << o.out << " (frame: " << lines.frame << ")\n";
  return 0;
}

}  // namespace

Command addDetectEdges(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand(
      "detect-edges", "Straight seams as intersection lines of the part's planes; writes a lines file (metres).");
  c->add_option("CLOUD", o->clouds,
                "point clouds: .pcd (ascii, binary, binary_compressed), .ply, .xyz/.txt/.asc/.pts/.csv; several are "
                "concatenated")
      ->required()
      ->type_name("CLOUD...");
  c->add_option("-o", o->out, "the lines file to write")->required()->type_name("LINES.txt");
  c->add_option("--config", o->config, "YAML over config/default.yaml; needs only the keys it changes")->type_name("F");
  c->add_option("--calibration", o->calibration, "calibration YAML: lines in the robot frame")->type_name("F");
  c->add_option("--json", o->json, "the edge report (planes, lines, corners, cylinders, curves, scale, timings_ms)")
      ->type_name("F");
  c->add_option("--curves", o->curves,
                "the curved seams (pipe to plate: circles, ellipses) as a paths file, every cylinders.curve_step")
      ->type_name("PATHS.txt");
  o->scaleOption = c->add_option("--scale", o->scale,
                                 "multiply the coordinates by S first, e.g. 0.001 for a cloud in millimetres "
                                 "(default: none; the cloud is checked to be in metres)")
                       ->check(numberAbove(0, 1e6))
                       ->type_name("S");
  return [o] { return run(*o); };
}

}  // namespace seamline::cli
