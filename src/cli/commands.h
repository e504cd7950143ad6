#pragma once
// One function per subcommand (one file each): it adds the subcommand and its
// options to the app and returns what runs it once the command line is parsed.
#include <CLI/CLI.hpp>

#include "cli/options.h"

namespace seamline::cli {

Command addDetectEdges(CLI::App& app);
Command addExtractSeam(CLI::App& app);
Command addCalibrate(CLI::App& app);
Command addCapture(CLI::App& app);
Command addGenerate(CLI::App& app);
Command addPoses(CLI::App& app);
Command addHandEye(CLI::App& app);
Command addMerge(CLI::App& app);

}  // namespace seamline::cli
