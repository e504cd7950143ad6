#include <algorithm>
#include <iostream>
#include <memory>

#include "capture/capture_source.h"
#include "capture/frame_processing.h"
#include "capture/playback/recording.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/run_progress.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "core/output_set.h"
#include "sim/scenes.h"

namespace seamline::cli {

namespace {

struct Options {
  std::string backend, device, input, merge = "median", record, config, out;
  int frames = 5;
  double clip = 0;
  bool list = false, overwrite = false;
  CLI::Option *deviceOption = nullptr, *clipOption = nullptr;
};

// What is there: connected devices per backend, and how to open the rest.
// Nothing is listed that is not there (no test device, no simulated scene as a
// device).
int list(const capture::CaptureOptions& options) {
  const auto built = capture::availableBackends();
  auto has = [&](const char* b) { return std::find(built.begin(), built.end(), b) != built.end(); };
  for (const char* backend : {"openni2", "freenect", "realsense"}) {
    std::cout << backend << ":\n";
    if (!has(backend)) {
      try {
        capture::makeCaptureSource(backend, options);
      } catch (const Error& e) {
        std::cout << "  not built: " << e.what() << "\n";
      }
      continue;
    }
    try {
      auto source = capture::makeCaptureSource(backend, options);
      const auto devices = source->listDevices();
      if (devices.empty()) std::cout << "  no device connected\n";
      for (const auto& d : devices) std::cout << "  " << d.uri << "  (" << d.name << ")\n";
    } catch (const Error& e) {
      std::cout << "  not available: " << e.what() << "\n";
    }
    if (std::string(backend) == "openni2")
      std::cout << "  also: --device Dummy (OpenNI2's test device), --device FILE.oni (an OpenNI2 recording)\n";
  }
  std::string scenes;
  for (const auto& s : sim::sceneNames()) scenes += (scenes.empty() ? "" : ", ") + s;
  std::cout << "sim: the simulated sensor, no hardware; --device is a scene: " << scenes << "\n"
            << "playback: a recording folder, --input DIR\n";
  return 0;
}

int run(const Options& o) {
  capture::CaptureOptions options;
  if (o.list) {
    options.sim = loadConfigOption(o.config).sim;
    return list(options);
  }
  if (o.backend.empty())
    throw UsageError("capture needs --backend openni2|freenect|realsense|sim|playback (or --list)");
  if (o.out.empty()) throw UsageError("capture needs -o CLOUD.pcd");
  if (o.backend == "playback" && o.input.empty() && !o.deviceOption->count())
    throw UsageError("--backend playback needs --input DIR");
  if (o.overwrite && o.record.empty()) throw UsageError("--overwrite replaces a recording: it needs --record DIR");

  OutputSet outputs;
  if (!o.config.empty()) outputs.addInput(o.config);
  const std::string recording = o.backend == "playback" ? (o.deviceOption->count() ? o.device : o.input) : "";
  if (!recording.empty()) outputs.addInput(recording);
  const std::size_t cloudOut = outputs.addFile(o.out, "-o");
  // The new recording goes into a folder of its own until the run has succeeded.
  const std::string recordInto =
      o.record.empty() ? "" : outputs.addFolder(o.record, "--record", o.overwrite, "associations.txt");

  options.sim = loadConfigOption(o.config).sim;
  options.input = o.input;
  capture::CloudOptions cloudOptions;
  if (o.clipOption->count()) cloudOptions.clip_distance = o.clip;
  const capture::MergeMode merge = capture::parseMergeMode(o.merge);

  auto source = capture::makeCaptureSource(o.backend, options);
  source->open(o.deviceOption->count() ? o.device : (o.backend == "playback" ? o.input : ""));
  std::unique_ptr<capture::Recorder> recorder;
  if (!recordInto.empty()) recorder = std::make_unique<capture::Recorder>(recordInto);
  RunProgress run;
  source->start();
  std::vector<capture::RgbdFrame> grabbed;
  for (int i = 0; i < o.frames; ++i) {
    // Ctrl+C between frames: the recording folder is new and goes with the OutputSet.
    try {
      run.progress()->report(double(i) / o.frames, "frames");
    } catch (const CancelledError&) {
      source->stop();
      throw;
    }
    capture::RgbdFrame f;
    const capture::GrabResult r = source->grab(f);
    if (!r.ok) {
      if (r.end && !grabbed.empty()) break;  // a shorter recording: use what it has
      source->stop();
      throw Error("capture failed after " + std::to_string(grabbed.size()) + " frame(s): " + r.error);
    }
    if (recorder) recorder->write(f);
    grabbed.push_back(std::move(f));
  }
  source->stop();
  const PointCloud cloud = capture::mergeFrames(grabbed, merge, cloudOptions);
  outputs.write(
      cloudOut, [&](std::ostream& f) { writePcd(cloud, f); }, true);
  run.checkCancelled();
  outputs.commit();
  run.finish();
  std::cout << "seamline-cli: " << grabbed.size() << " frame(s) from " << o.backend << ", merged by " << o.merge << ": "
            << countFinite(cloud) << " valid points (" << cloud.width << "x" << cloud.height << "); wrote " << o.out;
  if (recorder) std::cout << "; recorded " << recorder->frames() << " frame(s) in " << o.record;
  std::cout << "\n";
  return 0;
}

}  // namespace

Command addCapture(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* c =
      app.add_subcommand("capture", "Grab RGB-D frames from a sensor or a recording, merge them, write a cloud.");
  c->add_option("--backend", o->backend,
                "openni2 (Kinect through OpenNI2, Xtion, .oni files), freenect (Kinect v1 through libfreenect), "
                "realsense (D400, when built with the SDK), sim, playback")
      ->check(CLI::IsMember({"openni2", "freenect", "realsense", "sim", "playback"}));
  o->deviceOption =
      c->add_option(
           "--device", o->device,
           "openni2: a URI from --list, Dummy for the test device, FILE.oni for a recording (default: the first); "
           "freenect: the Kinect's number from --list (default 0); realsense: a serial number; sim: a scene; "
           "playback: the folder")
          ->type_name("URI");
  c->add_option("--input", o->input, "playback: the recording folder")->type_name("DIR");
  c->add_option("--frames", o->frames, "frames to grab and merge")
      ->check(wholeNumber(1, 10000))
      ->type_name("N")
      ->capture_default_str();
  c->add_option("--merge", o->merge, "median: per-pixel temporal median, organized; concat: all frames' points")
      ->check(CLI::IsMember({"median", "concat"}))
      ->capture_default_str();
  c->add_option("--record", o->record, "also record the raw frames into this folder (it must be new or empty)")
      ->type_name("DIR");
  c->add_flag("--overwrite", o->overwrite, "with --record: replace the recording already in DIR");
  o->clipOption = c->add_option("--clip", o->clip, "drop depths beyond M metres (default 0: keep all)")
                      ->check(number(0, 100, "m"))
                      ->type_name("M");
  c->add_option("--config", o->config, "YAML over config/default.yaml (the sim: section for --backend sim)")
      ->type_name("F");
  c->add_option("-o", o->out, "the cloud to write (binary PCD)")->type_name("CLOUD.pcd");
  c->add_flag("--list", o->list, "list the devices of every backend");
  return [o] { return run(*o); };
}

}  // namespace seamline::cli
