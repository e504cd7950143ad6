#include <sys/stat.h>

#include <iostream>
#include <memory>

#include "calib/board_detection.h"
#include "calib/hand_eye.h"
#include "calib/hand_eye_io.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/run_progress.h"
#include "core/errors.h"
#include "core/output_set.h"
#include "core/stage_timer.h"

namespace seamline::cli {

namespace {

struct Options {
  std::string pairs, images, flange, board = "9x6:0.025", intrinsics, out, json, method = "refined", writePairs;
  bool eyeToHand = false;
  CLI::Option *boardOption = nullptr, *intrinsicsOption = nullptr;
};

void checkUsage(const Options& o) {
  if (o.pairs.empty() == o.images.empty())
    throw UsageError("handeye needs either --pairs POSES.csv or --images DIR with --flange-poses FLANGE.csv");
  if (!o.images.empty() && o.flange.empty())
    throw UsageError(
        "--images needs --flange-poses FLANGE.csv: the flange's pose for each image, in the images' order");
  if (!o.pairs.empty()) {
    if (!o.flange.empty()) throw UsageError("--flange-poses goes with --images (--pairs has the flange poses in it)");
    if (o.boardOption->count() || o.intrinsicsOption->count() || !o.writePairs.empty())
      throw UsageError("--board, --intrinsics and --write-pairs go with --images");
  }
}

bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

// The images' pose pairs; each image without a board is reported and left out.
std::vector<calib::PosePair> pairsFromImages(const Options& o, const std::vector<std::string>& images, RunProgress& run,
                                             std::vector<calib::BoardView>& views) {
  const calib::Board board = calib::parseBoard(o.board);
  std::string intrinsics = o.intrinsics;
  if (intrinsics.empty()) {
    if (!exists(o.images + "/intrinsics.yaml"))
      throw Error(
          "no intrinsics for the colour camera: give --intrinsics F (fx, fy, cx, cy, width, height in px), "
          "or use a recording folder (capture --record), whose intrinsics.yaml is read");
    intrinsics = o.images + "/intrinsics.yaml";
  }
  const calib::CameraIntrinsics k = calib::readIntrinsicsFile(intrinsics);
  const std::vector<Eigen::Isometry3d> flange = calib::readFlangePosesCsv(o.flange);
  if (flange.size() != images.size())
    throw Error("'" + o.images + "' has " + std::to_string(images.size()) + " images but '" + o.flange + "' has " +
                std::to_string(flange.size()) + " flange poses; give one pose per image, in the images' order");
  views = calib::detectBoards(images, board, k, run.progress());
  for (const auto& v : views)
    if (!v.found) std::cerr << "seamline-cli: warning: '" << v.image << "' left out: " << v.reason << "\n";
  std::vector<calib::PosePair> pairs = calib::pairsFromViews(views, flange);
  if (pairs.size() < 3)
    throw Error("the board was found in " + std::to_string(pairs.size()) + " of " + std::to_string(images.size()) +
                " images; hand-eye calibration needs at least 3 (better 10 to 20)");
  return pairs;
}

int run(const Options& o) {
  checkUsage(o);
  OutputSet outputs;
  std::vector<std::string> images;
  for (const auto& in : {o.pairs, o.flange, o.intrinsics})
    if (!in.empty()) outputs.addInput(in);
  if (!o.images.empty()) {
    images = calib::listImages(o.images);
    for (const auto& i : images) outputs.addInput(i);
  }
  const std::size_t yamlOut = outputs.addFile(o.out, "-o");
  const std::size_t jsonOut = o.json.empty() ? 0 : outputs.addFile(o.json, "--json");
  const std::size_t pairsOut = o.writePairs.empty() ? 0 : outputs.addFile(o.writePairs, "--write-pairs");

  RunProgress run;
  StageTimer timer;
  std::vector<calib::BoardView> views;
  const std::vector<calib::PosePair> pairs =
      o.pairs.empty() ? pairsFromImages(o, images, run, views) : calib::readPosePairsCsv(o.pairs);
  calib::HandEyeOptions options;
  options.method = calib::parseMethod(o.method);
  options.setup = o.eyeToHand ? calib::HandEyeSetup::EyeToHand : calib::HandEyeSetup::EyeInHand;
  const calib::HandEyeResult result = calib::calibrateHandEye(pairs, options, run.progress());
  const double ms = timer.lap("total");
  outputs.write(yamlOut, calib::formatHandEyeYaml(result));
  if (!o.json.empty()) outputs.write(jsonOut, calib::handEyeJson(result, pairs, views, ms));
  if (!o.writePairs.empty()) outputs.write(pairsOut, calib::formatPosePairsCsv(pairs));
  run.checkCancelled();
  outputs.commit();
  run.finish();
  std::cout << calib::handEyeTable(result) << "seamline-cli: " << pairs.size() << " pose pairs";
  if (!images.empty()) std::cout << " from " << images.size() << " images";
  std::cout << "; wrote " << o.out << "\n";
  return 0;
}

}  // namespace

Command addHandEye(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand(
      "handeye",
      "Hand-eye calibration: the camera's pose on the flange (eye-in-hand) or in the robot base (eye-to-hand), from "
      "pose pairs or chessboard images, with the residual table.");
  c->add_option(
       "--pairs", o->pairs,
       "CSV rows fx,fy,fz,fqw,fqx,fqy,fqz,tx,ty,tz,tqw,tqx,tqy,tqz: the flange in the base, then the target in "
       "the camera (m, unit quaternions w x y z)")
      ->type_name("POSES.csv");
  c->add_option("--images", o->images,
                "a folder of the colour images of a chessboard, one per flange pose (natural order of the names; a "
                "recording's rgb/)")
      ->type_name("DIR");
  c->add_option("--flange-poses", o->flange, "with --images: CSV rows fx,fy,fz,fqw,fqx,fqy,fqz, one per image (m)")
      ->type_name("FLANGE.csv");
  o->boardOption =
      c->add_option("--board", o->board, "with --images: inner corners W x H and the square's side in m (W + H odd)")
          ->type_name("WxH:SQUARE_M")
          ->check(CLI::Validator(
              [](std::string& t) -> std::string {
                try {
                  calib::parseBoard(t);
                } catch (const Error& e) {
                  return e.what();
                }
                return "";
              },
              ""))
          ->capture_default_str();
  o->intrinsicsOption = c->add_option("--intrinsics", o->intrinsics,
                                      "with --images: the colour camera's YAML (width, height, fx, fy, cx, cy px, "
                                      "optional distortion); default DIR/intrinsics.yaml of a recording")
                            ->type_name("F");
  c->add_option("-o", o->out, "the hand-eye YAML to write (the calibration YAML with kind, target, residuals)")
      ->required()
      ->type_name("HANDEYE.yaml");
  c->add_option("--method", o->method,
                "tsai, park, horaud, andreff, daniilidis (OpenCV's closed forms) or refined (from the best closed "
                "form, all pairs' residuals minimised together)")
      ->check(CLI::IsMember(calib::methodNames()))
      ->type_name("METHOD")
      ->capture_default_str();
  c->add_flag("--eye-to-hand", o->eyeToHand,
              "the camera is fixed and the robot holds the target (default: the camera on the flange)");
  c->add_option("--json", o->json, "the report (transform, target, residuals, closed forms, images, timings_ms)")
      ->type_name("F");
  c->add_option("--write-pairs", o->writePairs, "with --images: also write the pose pairs found, as a --pairs CSV")
      ->type_name("F");
  return [o] { return run(*o); };
}

}  // namespace seamline::cli
