#include "app/jobs/colour_seam_jobs.h"

#include "app/commands/path_edit_command.h"
#include "app/commands/replace_detection_command.h"
#include "app/jobs/job_gate.h"
#include "app/jobs/notices.h"
#include "app/session.h"
#include "core/config_params.h"
#include "core/errors.h"
#include "seam/color_mask.h"
#include "seam/path_file.h"
#include "seam/seam_pipeline.h"

namespace seamline::app {

namespace {
QString qs(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

ColourSeamJobs::ColourSeamJobs(Session* session, JobGate* gate, Notices* notices, QObject* parent)
    : QObject(parent), session_(session), gate_(gate), notices_(notices) {}

std::vector<std::uint8_t> ColourSeamJobs::previewMask(const SeamParams& params, std::size_t* marked) const {
  if (marked) *marked = 0;
  const auto cloud = session_->cloud();
  if (!cloud || !cloud->hasColor()) return {};
  std::vector<std::uint8_t> mask;
  try {
    mask = seam::colourMask(*cloud, params);
  } catch (const Error&) {
    return {};
  }
  if (marked)
    for (auto m : mask) *marked += m;
  return mask;
}

void ColourSeamJobs::extract(const SeamParams& params) {
  if (!session_->hasCloud()) {
    emit notices_->error(tr("Nothing to extract"), tr("Open a cloud with colour first (File > Open cloud)."));
    emit finished(false);
    return;
  }
  if (gate_->busy()) {
    emit notices_->error(tr("Busy"), tr("Wait for \"%1\" to finish, or cancel it.").arg(gate_->title()));
    emit finished(false);
    return;
  }
  auto cloud = session_->cloud();
  auto previous = session_->seamResult();
  const SeamStage from = previous ? firstAffectedSeamStage(session_->config().seam, params) : SeamStage::Mask;
  auto next = std::make_shared<seam::SeamResult>();
  gate_->start(
      JobKind::ColourSeam, tr("Extract the colour seam"),
      [cloud, previous, next, params, from](Progress& progress) {
        if (previous) *next = *previous;
        seam::rerunSeamPipeline(*cloud, params, from == SeamStage::None ? SeamStage::Frames : from, *next, &progress);
      },
      [this, cloud, next, params](const JobOutcome& outcome) {
        if (outcome.ok() && session_->cloud() != cloud) {
          notices_->info(tr("Colour seam: its cloud was replaced meanwhile; the path is dropped"));
          emit finished(false);
          return;
        }
        if (!outcome.ok()) {
          if (outcome.status == JobOutcome::Status::Failed) {
            emit notices_->logMessage(LogLevel::Error, tr("Colour seam: %1").arg(outcome.error));
            emit notices_->error(tr("No colour seam"), outcome.error);
          } else {
            notices_->info(tr("Colour seam: cancelled; the previous path is unchanged"));
          }
          emit finished(false);
          return;
        }
        QStringList counts, stages;
        for (const auto& [name, n] : next->counts) counts << QString("%1 %2").arg(qs(name)).arg(n);
        for (const auto& [name, ms] : next->timings_ms) stages << QString("%1 %2").arg(qs(name)).arg(ms, 0, 'f', 1);
        notices_->info(tr("Colour seam: a path of %1 mm in %2 samples%3, spline residual %4 mm rms; points after each "
                          "stage: %5; ms per stage: %6")
                           .arg(pathLength(next->path) * 1000, 0, 'f', 1)
                           .arg(next->path.size())
                           .arg(next->closed ? tr(" (a closed loop)") : QString())
                           .arg(next->spline.residual_rms * 1000, 0, 'f', 3)
                           .arg(counts.join(", "), stages.join(", ")));
        Detection d = session_->detection();
        d.config.seam = params;
        d.seam = next;
        d.paths = {OrientedPath{0, next->path, std::string()}};
        session_->undoStack()->push(new ReplaceDetectionCommand(session_, d, tr("Extract the colour seam")));
        emit finished(true);
      });
}

bool ColourSeamJobs::applyPathEdit(const PathTool& tool, const QString& text) {
  std::vector<OrientedPath> after;
  try {
    after = tool(session_->paths());
  } catch (const Error& err) {
    notices_->warning(qs(err.what()));
    emit notices_->status(qs(err.what()));
    return false;
  }
  session_->undoStack()->push(new PathEditCommand(session_, std::move(after), text));
  return true;
}

bool ColourSeamJobs::exportPath(const QString& path, bool robot_frame) {
  if (session_->paths().empty()) {
    emit notices_->error(tr("Nothing to export"), tr("There is no colour-seam path: extract one first."));
    return false;
  }
  if (robot_frame && !session_->calibration() && !session_->cloudInRobotFrame()) {
    emit notices_->error(tr("No calibration"),
                         tr("The robot frame needs a calibration: load one first (File > Load calibration)."));
    return false;
  }
  const std::optional<SimilarityTransform> transform = session_->exportTransform(robot_frame);
  const SimilarityTransform* robot = transform ? &*transform : nullptr;
  try {
    if (session_->paths().size() != 1) throw Error("several paths: not written (one path per file in this version)");
    seam::writePathFile(session_->paths().front().points, robot, path.toStdString());
  } catch (const Error& e) {
    emit notices_->error(tr("Export failed"), qs(e.what()));
    return false;
  }
  notices_->info(tr("Exported the colour-seam path (%1 samples) to %2 (frame: %3)")
                     .arg(session_->paths().front().points.size())
                     .arg(path, robot ? "robot" : "sensor"));
  return true;
}

}  // namespace seamline::app
