#include "app/jobs/colour_seam_jobs.h"

#include <algorithm>

#include "app/commands/replace_detection_command.h"
#include "app/jobs/job_gate.h"
#include "app/jobs/notices.h"
#include "app/qt_text.h"
#include "app/seam_paths.h"
#include "app/session.h"
#include "core/config_params.h"
#include "core/errors.h"
#include "seam/color_mask.h"
#include "seam/seam_pipeline.h"

namespace seamline::app {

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

namespace {

// The other blobs' paths (every blob but `main.blob`'s), each re-run from the
// blob stage on `main`'s mask; a blob too small or too tangled for a path is
// left out and named in `skipped`.
std::vector<std::vector<OrientedPoint>> otherBlobPaths(const PointCloud& cloud, const SeamParams& params,
                                                       const seam::SeamResult& main, Progress& progress,
                                                       std::vector<std::string>* skipped) {
  std::vector<std::vector<OrientedPoint>> out;
  // Colour path ids stay below the curves' (app/seam_paths.h).
  const std::size_t most = std::min<std::size_t>(main.blobs_found, kCurvePathIdBase);
  for (std::size_t b = 0; b < most; ++b) {
    if (static_cast<int>(b) == params.blob) continue;
    progress.throwIfCancelled();
    SeamParams p = params;
    p.blob = static_cast<int>(b);
    seam::SeamResult r = main;
    // The other blobs share the second half of the bar.
    Progress::Span span(&progress, 0.5 + 0.5 * double(b) / double(most), 0.5 + 0.5 * double(b + 1) / double(most),
                        "blob " + std::to_string(b + 1));
    try {
      seam::rerunSeamPipeline(cloud, p, SeamStage::Blobs, r, &progress);
      out.push_back(std::move(r.path));
    } catch (const CancelledError&) {
      throw;
    } catch (const Error& e) {
      skipped->push_back("blob " + std::to_string(b + 1) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace

void ColourSeamJobs::extract(const SeamParams& params, bool every_blob) {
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
  auto others = std::make_shared<std::vector<std::vector<OrientedPoint>>>();
  auto skipped = std::make_shared<std::vector<std::string>>();
  gate_->start(
      JobKind::ColourSeam, every_blob ? tr("Extract the colour seams") : tr("Extract the colour seam"),
      [cloud, previous, next, params, from, every_blob, others, skipped](Progress& progress) {
        if (previous) *next = *previous;
        {
          Progress::Span span(&progress, 0, every_blob ? 0.5 : 1, "colour seam");
          seam::rerunSeamPipeline(*cloud, params, from == SeamStage::None ? SeamStage::Frames : from, *next, &progress);
        }
        if (every_blob) *others = otherBlobPaths(*cloud, params, *next, progress, skipped.get());
      },
      [this, cloud, next, params, others, skipped](const JobOutcome& outcome) {
        landExtraction(outcome, cloud, next, params, *others, *skipped);
      });
}

void ColourSeamJobs::landExtraction(const JobOutcome& outcome, const std::shared_ptr<const PointCloud>& cloud,
                                    const std::shared_ptr<const seam::SeamResult>& next, const SeamParams& params,
                                    const std::vector<std::vector<OrientedPoint>>& others,
                                    const std::vector<std::string>& skipped) {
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
  // The chosen blob's path first (P1), then the other blobs' by size.
  std::vector<OrientedPath> colour{OrientedPath{0, next->path}};
  for (const auto& p : others) colour.emplace_back(static_cast<int>(colour.size()), p);
  if (colour.size() > 1 || next->blobs_found > 1)
    notices_->info(tr("Colour seam: %1 marker blob(s), %2 path(s)").arg(next->blobs_found).arg(colour.size()));
  for (const auto& s : skipped) notices_->warning(tr("Colour seam: no path for %1").arg(qs(s)));
  Detection d = session_->detection();
  d.config.seam = params;
  d.seam = next;
  d.paths = withColourPaths(d.paths, std::move(colour));
  const QString text = others.empty() ? tr("Extract the colour seam") : tr("Extract the colour seams");
  // The old colour paths' own weld settings go with them, in the same undo step.
  pushDetection(session_, d, withoutPathWelds(session_->weld(), false), text);
  emit finished(true);
}

}  // namespace seamline::app
