#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>

#include "calib/calibration_file.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/run_progress.h"
#include "core/cloud_checks.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "core/output_set.h"
#include "core/stage_timer.h"
#include "seam/path_file.h"
#include "seam/seam_pipeline.h"

namespace seamline::cli {

namespace {

struct Options {
  std::string cloud, out, config, calibration, json;
  std::string hue, sat, val;
  int points = 0;
  double scale = 1.0;
  CLI::Option *hueOption = nullptr, *satOption = nullptr, *valOption = nullptr, *pointsOption = nullptr,
              *scaleOption = nullptr;
};

int run(const Options& o) {
  OutputSet outputs;
  outputs.addInput(o.cloud);
  if (!o.config.empty()) outputs.addInput(o.config);
  if (!o.calibration.empty()) outputs.addInput(o.calibration);
  const std::size_t pathOut = outputs.addFile(o.out, "-o");
  const std::size_t jsonOut = o.json.empty() ? 0 : outputs.addFile(o.json, "--json");

  SeamParams p = loadConfigOption(o.config).seam;
  if (o.hueOption->count()) p.hue = parseIntRange(o.hue);
  if (o.satOption->count()) p.sat = parseIntRange(o.sat);
  if (o.valOption->count()) p.val = parseIntRange(o.val);
  if (o.hueOption->count() || o.satOption->count() || o.valOption->count()) useHsv(p);
  if (o.pointsOption->count()) p.points = o.points;
  validateSeamParams(p);
  std::optional<calib::CalibrationFile> calibration;
  if (!o.calibration.empty()) calibration = calib::readCalibrationFile(o.calibration);
  RunProgress run;
  StageTimer timer;
  PointCloud cloud;
  {
    run.stage("loading");
    RunProgress::Interruptible nothingWrittenYet;
    cloud = loadWithScaleOption({o.cloud}, o.scaleOption->count() ? o.scale : 0.0, run.progress()).cloud;
  }
  const double loadMs = timer.lap("load");
  const std::optional<SimilarityTransform> toRobot =
      robotFrameMap(cloud, o.cloud, calibration ? &calibration->transform : nullptr);
  const SimilarityTransform* robot = toRobot ? &*toRobot : nullptr;

  seam::SeamResult r;
  try {
    r = seam::extractSeam(cloud, p, run.progress());
  } catch (const CancelledError&) {
    throw;
  } catch (const Error& e) {
    // The engine names config keys; on the command line the colour limits are flags too.
    const std::string m = e.what();
    if (m.find("seam.hue") == std::string::npos) throw;
    throw Error(m + " (on the command line: --hue, --sat, --val, or --config F)");
  }
  outputs.write(pathOut, seam::formatPathFile(r.path, robot));
  if (!o.json.empty()) outputs.write(jsonOut, seam::seamReportJson(r, robot, {{"load", loadMs}}));
  run.checkCancelled();
  outputs.commit();
  run.finish();
  std::cout << "seamline-cli: " << r.counts[1].second << " marker points, path " << r.spline.t1 - r.spline.t0
            << " m long, " << r.path.size() << " samples, residual " << r.spline.residual_rms * 1000 << " mm, in "
            << static_cast<int>(r.total_ms + 0.5) << " ms; wrote " << o.out << "\n";
  return 0;
}

}  // namespace

Command addExtractSeam(CLI::App& app) {
  auto o = std::make_shared<Options>();
  const SeamParams d;
  o->hue = rangeText(d.hue);
  o->sat = rangeText(d.sat);
  o->val = rangeText(d.val);
  o->points = d.points;
  CLI::App* c = app.add_subcommand(
      "extract-seam", "A colour-marked seam as a path with a tangent and surface normal at every point (metres).");
  c->add_option("CLOUD", o->cloud, "a cloud with colour (.pcd, .ply, .xyz with r g b)")->required();
  c->add_option("-o", o->out, "the path file to write")->required()->type_name("PATH.txt");
  o->hueOption = c->add_option("--hue", o->hue, "hue limits, OpenCV 8-bit (0-179, 180 = 0); LO > HI wraps around red")
                     ->check(intRange(180, true))
                     ->type_name("LO:HI")
                     ->capture_default_str();
  o->satOption = c->add_option("--sat", o->sat, "saturation limits, 0-255")
                     ->check(intRange(255, false))
                     ->type_name("LO:HI")
                     ->capture_default_str();
  o->valOption = c->add_option("--val", o->val, "value (brightness) limits, 0-255")
                     ->check(intRange(255, false))
                     ->type_name("LO:HI")
                     ->capture_default_str();
  o->pointsOption = c->add_option("--points", o->points, "samples along the path (seam.points)")
                        ->check(wholeNumber(2, 100000))
                        ->type_name("N")
                        ->capture_default_str();
  c->add_option("--config", o->config, "YAML over config/default.yaml (the seam: section)")->type_name("F");
  c->add_option("--calibration", o->calibration, "calibration YAML: the path in the robot frame")->type_name("F");
  c->add_option("--json", o->json, "the seam report (counts, spline, residual_rms, points, timings_ms)")
      ->type_name("F");
  o->scaleOption = c->add_option("--scale", o->scale,
                                 "multiply the coordinates by S first, e.g. 0.001 for a cloud in millimetres "
                                 "(default: none; the cloud is checked to be in metres)")
                       ->check(numberAbove(0, 1e6))
                       ->type_name("S");
  return [o] { return run(*o); };
}

}  // namespace seamline::cli
