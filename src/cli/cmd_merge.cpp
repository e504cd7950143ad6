#include <iostream>
#include <memory>

#include "calib/hand_eye_io.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/run_progress.h"
#include "core/cloud_checks.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "core/output_set.h"
#include "core/stage_timer.h"
#include "registration/merge_report.h"
#include "registration/merge_views.h"

namespace seamline::cli {

namespace {

struct Options {
  std::vector<std::string> clouds;
  std::string flange, handEye, out, json;
  bool refine = false;
  double scale = 1.0, icpDistance = 0.02;
  CLI::Option* scaleOption = nullptr;
};

calib::HandEyeFile readEyeInHand(const std::string& path) {
  const calib::HandEyeFile f = calib::readHandEyeFile(path);
  if (f.setup != calib::HandEyeSetup::EyeInHand)
    throw Error("'" + path +
                "' is an eye-to-hand calibration (a fixed camera in the base): merge needs the camera on "
                "the flange (eye-in-hand); a fixed camera's captures share one frame already (detect-edges "
                "--calibration)");
  return f;
}

int run(const Options& o) {
  OutputSet outputs;
  for (const auto& c : o.clouds) outputs.addInput(c);
  outputs.addInput(o.flange);
  outputs.addInput(o.handEye);
  const std::size_t cloudOut = outputs.addFile(o.out, "-o");
  const std::size_t jsonOut = o.json.empty() ? 0 : outputs.addFile(o.json, "--json");

  // The small files first: a wrong count or hand-eye file fails before the clouds load.
  const std::vector<Eigen::Isometry3d> flange = calib::readFlangePosesCsv(o.flange);
  if (flange.size() != o.clouds.size())
    throw Error("there are " + std::to_string(o.clouds.size()) + " clouds but '" + o.flange + "' has " +
                std::to_string(flange.size()) + " flange poses; give one pose per cloud, in the clouds' order");
  const calib::HandEyeFile handEye = readEyeInHand(o.handEye);
  RunProgress run;
  StageTimer timer;
  std::vector<PointCloud> clouds;
  for (const auto& path : o.clouds) {
    run.stage("loading");
    RunProgress::Interruptible nothingWrittenYet;
    clouds.push_back(loadOneWithScaleOption(path, o.scaleOption->count() ? o.scale : 0.0));
  }
  const double loadMs = timer.lap("load");
  registration::MergeOptions options;
  options.refine = o.refine;
  options.icp.max_distance = o.icpDistance;
  const registration::MergeResult result =
      registration::mergeViews(clouds, flange, handEye.hand_eye, options, run.progress());
  clouds.clear();
  const double mergeMs = timer.lap("merge");
  run.stage("writing");
  outputs.write(
      cloudOut, [&](std::ostream& f) { writePcd(result.cloud, f); }, true);
  if (!o.json.empty())
    outputs.write(jsonOut, registration::mergeJson(result, o.clouds, flange, o.refine,
                                                   {{"load", loadMs}, {"merge", mergeMs}, {"total", mergeMs}}));
  run.checkCancelled();
  outputs.commit();
  run.finish();
  std::cout << registration::mergeTable(result, o.clouds, o.refine) << "seamline-cli: " << o.clouds.size() << " views, "
            << result.cloud.size() << " points in the robot base; wrote " << o.out << "\n";
  return 0;
}

}  // namespace

Command addMerge(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand(
      "merge",
      "Captures of one part from several robot poses (camera on the flange) merged into one cloud in the robot base, "
      "each point keeping its capture's sensor position; --refine aligns the views on their overlap.");
  c->add_option("CLOUD", o->clouds, "the captures, each in its camera frame (.pcd, .ply, .xyz...)")
      ->required()
      ->type_name("CLOUD...");
  c->add_option("--flange-poses", o->flange,
                "CSV rows fx,fy,fz,fqw,fqx,fqy,fqz: the flange in the base at each capture "
                "(m, unit quaternions w x y z), in the clouds' order")
      ->required()
      ->type_name("FLANGE.csv");
  c->add_option("--hand-eye", o->handEye, "the eye-in-hand YAML of seamline-cli handeye (the camera in the flange)")
      ->required()
      ->type_name("HANDEYE.yaml");
  c->add_option("-o", o->out, "the merged cloud to write (binary PCD with the fields vp_x vp_y vp_z)")
      ->required()
      ->type_name("MERGED.pcd");
  c->add_flag("--refine", o->refine,
              "align the views by point-to-plane ICP over their overlap (the first view stays); reports each view's "
              "correction and the overlap residual");
  c->add_option("--icp-distance", o->icpDistance,
                "with --refine: the farthest correspondence of the first iterations, m (the misplacement it can undo)")
      ->check(numberAbove(0, 1, "m"))
      ->type_name("M")
      ->capture_default_str();
  c->add_option("--json", o->json, "the report (views, sensor poses, corrections, overlap, timings_ms)")
      ->type_name("F");
  o->scaleOption = c->add_option("--scale", o->scale,
                                 "multiply the clouds' coordinates by S first, e.g. 0.001 for clouds in millimetres "
                                 "(default: none; each cloud is checked to be in metres)")
                       ->check(numberAbove(0, 1e6))
                       ->type_name("S");
  return [o] { return run(*o); };
}

}  // namespace seamline::cli
