// seamline-cli: the headless face of Seamline (see docs/cli.md).
#include <exception>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/run_progress.h"
#include "core/build_info.h"
#include "core/errors.h"
#include "core/heap_setup.h"

namespace {

// The design's synopsis (other tools are written against its spellings) with the
// options added since: tests/e2e/test_cli_synopsis.cpp checks that it and the man
// page's name every option of every command, and nothing the parser does not know.
const char* kSynopsis =
    "Commands (seamline-cli COMMAND --help lists every option with its unit and default):\n"
    "  seamline-cli detect-edges CLOUD [CLOUD...] -o LINES.txt [--config F] [--calibration F] [--json F]\n"
    "                            [--curves PATHS.txt] [--scale S]\n"
    "  seamline-cli extract-seam CLOUD -o PATH.txt [--hue LO:HI] [--sat LO:HI] [--val LO:HI] [--points N]\n"
    "                            [--config F] [--calibration F] [--json F] [--scale S]\n"
    "  seamline-cli calibrate PAIRS.csv -o CALIB.yaml [--scale] [--json F]\n"
    "  seamline-cli capture --backend openni2|freenect|realsense|sim|playback [--device URI] [--input DIR]\n"
    "                       [--frames N] [--merge median|concat] [--record DIR [--overwrite]] [--clip M]\n"
    "                       [--config F] -o CLOUD.pcd\n"
    "  seamline-cli capture --list\n"
    "  seamline-cli generate SCENE -o CLOUD.pcd [--truth F] [--config F] [--seed N]\n"
    "                        [--sensor kinect|d435|ideal|line_scanner] [--distance M] [--azimuth DEG]\n"
    "                        [--elevation DEG] [--resolution WxH] [--tilt DEG] [--no-table] [--marker COLOUR]\n"
    "                        [--thickness M] [--weld none|bead|tacks|fillet] [--weld-size M] [--radius M]\n"
    "                        [--gap M] [--high-low M] [--bevel DEG] [--turn DEG] [--views N] [--view-step DEG]\n"
    "  seamline-cli poses LINES.txt|PATH.txt|PATHS.txt -o OUT [--format poses|rapid|urscript|csv]\n"
    "                     [--work-angle DEG] [--travel-angle DEG] [--step M] [--standoff M] [--calibration F]\n"
    "                     [--source TEXT] [--clearance CLOUD] [--config F]\n"
    "  seamline-cli handeye --pairs POSES.csv -o HANDEYE.yaml [--method tsai|park|horaud|andreff|daniilidis|refined]\n"
    "                       [--eye-to-hand] [--json F]\n"
    "  seamline-cli handeye --images DIR --flange-poses FLANGE.csv -o HANDEYE.yaml [--board WxH:SQUARE_M]\n"
    "                       [--intrinsics F] [--method ...] [--json F] [--write-pairs F]\n"
    "  seamline-cli merge CLOUD CLOUD... --flange-poses FLANGE.csv --hand-eye HANDEYE.yaml -o MERGED.pcd\n"
    "                     [--refine] [--json F] [--icp-distance M] [--scale S]\n"
    "Exit codes: 0 success, 1 an error in the input (the message says what), 2 a mistake in the command line.";

}  // namespace

int main(int argc, char** argv) {
  // First-touch page faults cost more than the pipeline's arithmetic on
  // virtual machines: freed memory stays in the heap, and huge pages back it.
  seamline::setUpHeap();

  CLI::App app{"Seamline: weld seams from point clouds, in metres.", "seamline-cli"};
  app.footer(kSynopsis);
  app.require_subcommand(1);
  app.fallthrough(false);
  app.set_version_flag(
      "--version", [] { return seamline::versionText("seamline-cli"); },
      "Print the version and the optional features built in, and exit");
  const std::vector<std::pair<std::string, seamline::cli::Command>> commands = {
      {"detect-edges", seamline::cli::addDetectEdges(app)}, {"extract-seam", seamline::cli::addExtractSeam(app)},
      {"calibrate", seamline::cli::addCalibrate(app)},      {"capture", seamline::cli::addCapture(app)},
      {"generate", seamline::cli::addGenerate(app)},        {"poses", seamline::cli::addPoses(app)},
      {"handeye", seamline::cli::addHandEye(app)},          {"merge", seamline::cli::addMerge(app)}};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);  // help on stdout, exit 0
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);  // the version on stdout, exit 0
  } catch (const CLI::ParseError& e) {
    const auto chosen = app.get_subcommands();
    // CLI11 says only "A subcommand is required" for a misspelt command: name it.
    if (chosen.empty() && argc > 1 && argv[1][0] != '-') {
      std::string names;
      for (const auto& c : commands) names += (names.empty() ? "" : ", ") + c.first;
      std::cerr << "seamline-cli: unknown command '" << argv[1] << "'; the commands are " << names << "\n"
                << "Run 'seamline-cli --help' for their options.\n";
      return 2;
    }
    std::cerr << "seamline-cli: " << e.what() << "\n";
    std::cerr << "Run 'seamline-cli " << (chosen.empty() ? std::string() : chosen.front()->get_name() + " ")
              << "--help' for the options.\n";
    return 2;
  }
  try {
    for (const auto& [name, run] : commands)
      if (app.got_subcommand(name)) return run();
    return 2;
  } catch (const seamline::cli::UsageError& e) {
    std::cerr << "seamline-cli: " << e.what() << "\n";
    return 2;
  } catch (const seamline::CancelledError&) {
    // Ctrl+C: the temporary files are gone with the OutputSet, nothing was replaced.
    std::cerr << "seamline-cli: cancelled; no output was changed\n";
    return seamline::cli::RunProgress::cancelledExitCode();
  } catch (const seamline::Error& e) {
    std::cerr << "seamline-cli: error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "seamline-cli: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "seamline-cli: error: " << e.what() << "\n";
    return 1;
  }
}
