#include <iostream>
#include <optional>

#include "calib/calibration_file.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "core/atomic_file.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "core/stage_timer.h"
#include "edges/edge_pipeline.h"
#include "edges/edge_report.h"

namespace seamline::cli {

int runDetectEdges(const std::vector<std::string>& argv) {
  const Args a = parseArgs(argv, {"-o", "--config", "--calibration", "--json"}, {});
  if (a.positional.empty()) throw UsageError("detect-edges needs at least one CLOUD file");
  if (!a.has("-o")) throw UsageError("detect-edges needs -o LINES.txt");
  const Config config = loadConfigOption(a.value("--config"));

  // Read everything before any output is touched, so bad input leaves old files alone.
  std::optional<calib::CalibrationFile> calibration;
  if (a.has("--calibration")) calibration = calib::readCalibrationFile(a.value("--calibration"));
  StageTimer timer;
  std::vector<PointCloud> clouds;
  for (const auto& path : a.positional) clouds.push_back(loadCloud(path));
  const PointCloud cloud = concatenateClouds(std::move(clouds));
  const double loadMs = timer.lap("load");

  const edges::EdgeResult result = edges::runEdgePipeline(cloud, config.edges);
  const SimilarityTransform* robot = calibration ? &calibration->transform : nullptr;
  const LinesFile lines = edges::toLinesFile(result, robot);

  const std::string linesText = formatLinesFile(lines);
  std::string jsonText;
  if (a.has("--json")) jsonText = edges::edgeReportJson(result, cloud, robot, {{"load", loadMs}});
  writeFileAtomically(a.value("-o"), [&](std::ostream& o) { o << linesText; });
  if (a.has("--json")) writeFileAtomically(a.value("--json"), [&](std::ostream& o) { o << jsonText; });

  int concave = 0;
  for (const auto& l : result.lines) concave += l.concave;
  std::cout << "seamline-cli: " << cloud.size() << " points, " << result.planes.size() << " planes, "
            << result.lines.size() << " lines (" << concave << " concave), " << result.corners.size()
            << " corners in " << static_cast<int>(result.total_ms + 0.5) << " ms; wrote " << a.value("-o")
            << " (frame: " << lines.frame << ")\n";
  return 0;
}

}  // namespace seamline::cli
