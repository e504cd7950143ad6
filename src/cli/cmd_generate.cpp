#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/options.h"
#include "cli/run_progress.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "core/output_set.h"
#include "sim/multi_view.h"
#include "sim/scenes.h"
#include "sim/simulator.h"

namespace seamline::cli {

namespace {

struct Options {
  std::string scene, out, truth, config;
  SimParams sim;  // the flags' values; applied over the config only when given
  std::string sensor, marker, resolution, weld;
  bool noTable = false;
  CLI::Option *seed = nullptr, *sensorOption = nullptr, *distance = nullptr, *azimuth = nullptr, *elevation = nullptr,
              *resolutionOption = nullptr, *markerOption = nullptr, *tilt = nullptr;
  // Real parts: each flag overrides its sim.* key when given.
  CLI::Option *thickness = nullptr, *weldOption = nullptr, *weldSize = nullptr, *radius = nullptr, *gap = nullptr,
              *highLow = nullptr, *bevel = nullptr, *turn = nullptr, *views = nullptr, *viewStep = nullptr;
};

// "scan.pcd", view 2 -> "scan-2.pcd": the clouds of a capture from several poses.
std::string viewPath(const std::string& out, int view) {
  const std::size_t slash = out.find_last_of('/');
  const std::size_t dot = out.find_last_of('.');
  const bool ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (ext ? out.substr(0, dot) : out) + "-" + std::to_string(view) + (ext ? out.substr(dot) : "");
}

void applyPartFlags(const Options& o, SimParams& s) {
  if (o.thickness->count()) s.plate_thickness = o.sim.plate_thickness;
  if (o.weldOption->count()) s.weld = *parseEnum<WeldKind>(o.weld);
  if (o.weldSize->count()) s.weld_size = o.sim.weld_size;
  if (o.radius->count()) s.root_radius = o.sim.root_radius;
  if (o.gap->count()) s.root_gap = o.sim.root_gap;
  if (o.highLow->count()) s.high_low = o.sim.high_low;
  if (o.bevel->count()) s.bevel_deg = o.sim.bevel_deg;
  if (o.turn->count()) s.turn_deg = o.sim.turn_deg;
  if (o.views->count()) s.views = o.sim.views;
  if (o.viewStep->count()) s.view_step_deg = o.sim.view_step_deg;
}

// Several poses: CLOUD-1.pcd ... CLOUD-N.pcd in the world frame, each with its
// pose as VIEWPOINT, and one truth in the world frame.
int runViews(const Options& o, const SimParams& s, OutputSet& outputs) {
  std::vector<std::size_t> cloudOut;
  for (int k = 1; k <= s.views; ++k) cloudOut.push_back(outputs.addFile(viewPath(o.out, k), "-o"));
  const std::size_t truthOut = o.truth.empty() ? 0 : outputs.addFile(o.truth, "--truth");
  RunProgress run;
  sim::MultiViewOutput out;
  {
    run.stage("simulating");
    RunProgress::Interruptible nothingWrittenYet;
    out = sim::simulateViews(o.scene, s);
  }
  run.stage("writing");
  std::size_t points = 0;
  for (std::size_t k = 0; k < out.clouds.size(); ++k) {
    outputs.write(
        cloudOut[k], [&](std::ostream& f) { writePcd(out.clouds[k], f); }, true);
    points += countFinite(out.clouds[k]);
  }
  if (!o.truth.empty()) outputs.write(truthOut, sim::formatTruthFile(out.truth));
  run.checkCancelled();
  outputs.commit();
  run.finish();
  std::cout << "seamline-cli: " << o.scene << " (" << sensorWord(s) << ", " << s.views << " views, " << s.width << "x"
            << s.height << ", " << s.distance << " m, seed " << s.seed << "): " << points << " valid points; wrote "
            << viewPath(o.out, 1) << " ... " << viewPath(o.out, s.views) << " (world frame)\n";
  return 0;
}

int run(const Options& o) {
  OutputSet outputs;
  if (!o.config.empty()) outputs.addInput(o.config);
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
  applyPartFlags(o, s);
  validateConfig(config);
  if (s.views > 1) return runViews(o, s, outputs);
  const std::size_t cloudOut = outputs.addFile(o.out, "-o");
  const std::size_t truthOut = o.truth.empty() ? 0 : outputs.addFile(o.truth, "--truth");
  RunProgress run;
  sim::SimOutput out;
  {
    // The simulator has no cancel points; nothing is written while it runs.
    run.stage("simulating");
    RunProgress::Interruptible nothingWrittenYet;
    out = sim::simulate(o.scene, s);
  }
  run.stage("writing");
  outputs.write(
      cloudOut, [&](std::ostream& f) { writePcd(out.cloud, f); }, true);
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

void addPartOptions(CLI::App* c, Options& o) {
  auto metres = [&](const char* name, double& field, const char* help, double lo, double hi) {
    return c->add_option(name, field, help)->check(number(lo, hi, "m"))->type_name("M")->capture_default_str();
  };
  o.thickness = metres("--thickness", o.sim.plate_thickness,
                       "the plates' (tjoint: the web's) thickness; 0 = the scene's own", 0, 0.05);
  o.weldOption = c->add_option("--weld", o.weld, "weld metal at the fillet and lap roots: none, bead, tacks, fillet")
                     ->check(CLI::IsMember(std::vector<std::string>(EnumNames<WeldKind>::names.begin(),
                                                                    EnumNames<WeldKind>::names.end())))
                     ->capture_default_str();
  o.weldSize = metres("--weld-size", o.sim.weld_size, "the weld metal's leg along each face", 0.001, 0.04);
  o.radius = metres("--radius", o.sim.root_radius, "tjoint: a rolled section's root radius", 0, 0.03);
  o.gap = metres("--gap", o.sim.root_gap, "buttjoint: the root gap; tjoint: the web this far above the base", 0, 0.03);
  o.highLow = metres("--high-low", o.sim.high_low, "buttjoint: the second plate this much higher", 0, 0.03);
  o.bevel = c->add_option("--bevel", o.sim.bevel_deg, "bevel: the bevel's angle from the vertical, degrees")
                ->check(number(10, 60, "deg"))
                ->type_name("DEG")
                ->capture_default_str();
  o.turn = c->add_option("--turn", o.sim.turn_deg, "tubepipe: the square tube's turn about the vertical, degrees")
               ->check(number(-180, 180, "deg"))
               ->type_name("DEG")
               ->capture_default_str();
  o.views = c->add_option("--views", o.sim.views,
                          "capture from N poses around the part (2-4): CLOUD-1.pcd ... in the world frame")
                ->check(wholeNumber(1, 4))
                ->type_name("N")
                ->capture_default_str();
  o.viewStep =
      c->add_option("--view-step", o.sim.view_step_deg, "azimuth between the poses, degrees; 0 = evenly around")
          ->check(number(0, 180, "deg"))
          ->type_name("DEG")
          ->capture_default_str();
}

}  // namespace

Command addGenerate(CLI::App& app) {
  auto o = std::make_shared<Options>();
  const SimParams d;
  o->sim = d;
  o->sensor = sensorWord(d);
  o->weld = enumName(d.weld);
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
  c->add_option("--truth", o->truth, "also write the true edges, corners, marker paths and curved seams")
      ->type_name("F");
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
  addPartOptions(c, *o);
  o->markerOption =
      c->add_option("--marker", o->marker, "marker colour of the marked scenes: " + joined(markerWords(), ", "))
          ->check(CLI::IsMember(markerWords()))
          ->type_name("COLOUR")
          ->capture_default_str();
  return [o] { return run(*o); };
}

}  // namespace seamline::cli
