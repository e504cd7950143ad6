#include <iostream>

#include "calib/calibration_file.h"
#include "calib/horn.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "core/atomic_file.h"

namespace seamline::cli {

int runCalibrate(const std::vector<std::string>& argv) {
  const Args a = parseArgs(argv, {"-o", "--json"}, {"--scale"});
  if (a.positional.size() != 1) throw UsageError("calibrate needs exactly one PAIRS.csv");
  if (!a.has("-o")) throw UsageError("calibrate needs -o CALIB.yaml");
  calib::CalibrationOptions options;
  options.estimate_scale = a.has("--scale");
  const calib::CalibrationFile result = calib::calibrate(calib::readPairsCsv(a.positional[0]), options);
  const std::string json = a.has("--json") ? calib::calibrationJson(result) : std::string();
  calib::writeCalibrationFile(result, a.value("-o"));
  if (a.has("--json")) writeFileAtomically(a.value("--json"), [&](std::ostream& o) { o << json; });
  std::cout << calib::residualTable(result) << "seamline-cli: wrote " << a.value("-o") << "\n";
  return 0;
}

}  // namespace seamline::cli
