#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/run_progress.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "core/output_set.h"
#include "sim/scenes.h"
#include "sim/simulator.h"

namespace seamline::cli {

namespace {

struct Options {
  std::string scene, out, truth, config;
  SimParams sim;  // the flags' values; applied over the config only when given
  std::string sensor, marker, resolution;
  bool noTable = false;
  CLI::Option *seed = nullptr, *sensorOption = nullptr, *distance = nullptr, *azimuth = nullptr, *elevation = nullptr,
              *resolutionOption = nullptr, *markerOption = nullptr, *tilt = nullptr;
};

int run(const Options& o) {
  OutputSet outputs;
  if (!o.config.empty()) outputs.addInput(o.config);
  const std::size_t cloudOut = outputs.addFile(o.out, "-o");
  const std::size_t truthOut = o.truth.empty() ? 0 : outputs.addFile(o.truth, "--truth");
  Config config = loadConfigOption(o.config);
  SimParams& s = config.sim;
  if (o.seed->count()) s.seed = o.sim.seed;
  if (o.sensorOption->count()) setSensor(s, o.sensor);
  if (o.distance->count()) s.distance = o.sim.distance;
  if (o.azimuth->count()) s.azimuth_deg = o.sim.azimuth_deg;
  if (o.elevation->count()) s.elevation_deg = o.sim.elevation_deg;
  if (o.tilt->count()) s.tilt_deg = o.sim.tilt_deg;
  if (o.noTable) s.table = false;
  if (o.markerOption->count()) setMarker(s, o.marker);
  if (o.resolutionOption->count()) std::tie(s.width, s.height) = parseResolution(o.resolution);
  validateConfig(config);
  RunProgress run;
  sim::SimOutput out;
  {
    // The simulator has no cancel points; nothing is written while it runs.
    run.stage("simulating");
    RunProgress::Interruptible nothingWrittenYet;
    out = sim::simulate(o.scene, s);
  }
  run.stage("writing");
  outputs.write(cloudOut, [&](std::ostream& f) { writePcd(out.cloud, f); }, true);
  if (!o.truth.empty()) outputs.write(truthOut, sim::formatTruthFile(out.truth));
  run.checkCancelled();
  outputs.commit();
  run.finish();
  std::cout << "seamline-cli: " << o.scene << " (" << sensorWord(s) << ", " << s.width << "x" << s.height << ", "
            << s.distance << " m, seed " << s.seed << "): " << countFinite(out.cloud) << " valid points; wrote "
            << o.out << "\n";
  return 0;
}

std::string joined(const std::vector<std::string>& words, const char* sep) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : sep) + w;
  return s;
}

}  // namespace

Command addGenerate(CLI::App& app) {
  auto o = std::make_shared<Options>();
  const SimParams d;
  o->sim = d;
  o->sensor = sensorWord(d);
  o->marker = markerWord(d);
  o->resolution = std::to_string(d.width) + "x" + std::to_string(d.height);
  CLI::App* c = app.add_subcommand(
      "generate", "A simulated depth-camera cloud of a mock-up (organized binary PCD with colour, sensor frame).");
  c->add_option("SCENE", o->scene,
                "the mock-up: " + joined(sim::sceneNames(), ", ") +
                    " (butt, usweep, tube, loop and vgroove carry a marker line)")
      ->required()
      ->check(CLI::IsMember(sim::sceneNames()));
  c->add_option("-o", o->out, "the cloud to write")->required()->type_name("CLOUD.pcd");
  c->add_option("--truth", o->truth, "also write the true edges, corners, marker paths and curved seams")->type_name("F");
  c->add_option("--config", o->config, "YAML over config/default.yaml (the sim: section)")->type_name("F");
  o->seed = c->add_option("--seed", o->sim.seed, "noise seed; the same seed gives the same cloud")
                ->check(wholeNumber(0, std::numeric_limits<long long>::max()))
                ->type_name("N")
                ->capture_default_str();
  o->sensorOption = c->add_option("--sensor", o->sensor, "noise model: " + joined(sensorWords(), ", "))
                        ->check(CLI::IsMember(sensorWords()))
                        ->capture_default_str();
  o->distance = c->add_option("--distance", o->sim.distance, "camera to part, m")
                    ->check(number(0.05, 20, "m"))
                    ->type_name("M")
                    ->capture_default_str();
  o->azimuth = c->add_option("--azimuth", o->sim.azimuth_deg, "camera around the part's vertical axis, degrees")
                   ->check(number(-360, 360, "deg"))
                   ->type_name("DEG")
                   ->capture_default_str();
  o->elevation = c->add_option("--elevation", o->sim.elevation_deg, "camera above the part's top plane, degrees")
                     ->check(number(-90, 90, "deg"))
                     ->type_name("DEG")
                     ->capture_default_str();
  o->resolutionOption = c->add_option("--resolution", o->resolution, "image size, px")
                            ->check(resolution())
                            ->type_name("WxH")
                            ->capture_default_str();
  o->tilt = c->add_option("--tilt", o->sim.tilt_deg, "pipe: the pipe's tilt from the plate's normal, degrees")
                ->check(number(0, 60, "deg"))
                ->type_name("DEG")
                ->capture_default_str();
  c->add_flag("--no-table", o->noTable, "no table under the part");
  o->markerOption = c->add_option("--marker", o->marker, "marker colour of the marked scenes: " + joined(markerWords(), ", "))
                        ->check(CLI::IsMember(markerWords()))
                        ->type_name("COLOUR")
                        ->capture_default_str();
  return [o] { return run(*o); };
}

}  // namespace seamline::cli
