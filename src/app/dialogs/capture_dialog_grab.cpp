// The capture dialog's grabs and recordings: where they go, how they are merged
// and saved, and how a grabbed cloud opens in the session.
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSettings>

#include "app/commands/replace_clouds_command.h"
#include "app/dialogs/capture_dialog.h"
#include "app/dialogs/capture_text.h"
#include "app/dialogs/robot_pose_grabs.h"
#include "app/session_file.h"
#include "capture/frame_processing.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "core/progress.h"
#include "ui_capture_dialog.h"

namespace seamline::app {

using namespace capture_text;

void CaptureDialog::grabFrames() {
  if (jobs_.busy() || grab_frames_ > 0) return;
  const int n = ui_->frames->value();
  if (!ensureFeed([this] { grabFrames(); })) return;
  // Asked before a new source starts, so that its first frames are the grab's.
  feed_->grab(n);
  grab_frames_ = n;
  showMessage(tr("Grabbing %1...").arg(framesText(n)), false);
  if (!feed_->running()) start();
  updateButtons();
}

void CaptureDialog::framesGrabbed() {
  if (!feed_) return;
  std::vector<capture::RgbdFrame> frames = feed_->takeGrabbed();
  const int asked = grab_frames_;
  grab_frames_ = 0;
  if (frames.empty()) {
    updateButtons();
    return;
  }
  QString error;
  const QString path = nextCapturePath(&error);
  if (path.isEmpty()) {
    reportError(error);
    emit grabFinished(false, QString());
    updateButtons();
    return;
  }
  const capture::MergeMode mode = capture::parseMergeMode(ui_->merge->currentData().toString().toStdString());
  const capture::CloudOptions options = cloudOptions();
  const int count = static_cast<int>(frames.size());
  const QString how = ui_->merge->currentText().toLower();
  auto input = std::make_shared<std::vector<capture::RgbdFrame>>(std::move(frames));
  auto valid = std::make_shared<std::size_t>(0);
  auto grabbed = std::make_shared<std::shared_ptr<PointCloud>>();
  showMessage(tr("Merging %1...").arg(framesText(count)), false);
  jobs_.start(
      JobKind::MergeFrames, tr("Merge the grabbed frames"),
      [input, mode, options, path, valid, grabbed](Progress& progress) {
        *grabbed = std::make_shared<PointCloud>(capture::mergeFrames(*input, mode, options));
        const PointCloud& cloud = **grabbed;
        *valid = countFinite(cloud);
        if (*valid == 0)
          throw Error(std::string("the grabbed frames have no valid depth") +
                      (options.clip_distance > 0 ? " nearer than the clipping distance" : ""));
        progress.throwIfCancelled();
        saveCloudPcd(cloud, path.toStdString());  // atomically: a failed write leaves no half file
      },
      [this, path, count, asked, how, valid, grabbed](const JobOutcome& outcome) {
        updateButtons();
        if (!outcome.ok()) {
          reportError(tr("The grab was not saved: %1").arg(outcome.error));
          emit grabFinished(false, QString());
          return;
        }
        QString summary =
            tr("%1 merged by %2: %3 valid points, saved as %4").arg(framesText(count), how).arg(*valid).arg(path);
        if (count < asked) summary += tr(" (the recording ended after %1 of %2)").arg(count).arg(framesText(asked));
        emit logMessage(LogLevel::Info, tr("Capture: %1").arg(summary));
        if (poses_->active()) {
          // It joins the captures of the other robot poses (one undo step): no new document.
          poses_->addGrab(path);
          return;
        }
        openInSession(path, summary, *grabbed);
      });
  updateButtons();
}

void CaptureDialog::openInSession(const QString& path, const QString& summary,
                                  std::shared_ptr<const PointCloud> cloud) {
  if (!workbench_) return;
  // One undo step within the document: Edit > Undo puts the previous cloud back
  // with its seams, so nothing is lost and nothing needs asking.
  Session* s = workbench_->session();
  s->undoStack()->push(new ReplaceCloudsCommand(s, {CloudSource{path, QFileInfo(path).size(), fileSha256(path)}},
                                                std::move(cloud), tr("Grab from %1").arg(device())));
  showMessage(tr("%1, and opened in the session (Edit > Undo puts the previous cloud back).").arg(summary), false);
  emit grabFinished(true, path);
}

QString CaptureDialog::nextCapturePath(QString* error) const {
  const QString folder = ui_->captureFolder->text().trimmed();
  if (folder.isEmpty()) {
    *error = tr("Choose a folder for the grabbed clouds.");
    return {};
  }
  if (!QDir().mkpath(folder)) {
    *error = tr("Cannot create the folder '%1' for the grabbed clouds.").arg(folder);
    return {};
  }
  QSettings().setValue("capture/folder", folder);
  QString name = backend() == "playback" ? QFileInfo(device()).fileName() : device();
  name.replace(QRegularExpression("[^A-Za-z0-9_-]+"), "_");
  name = name.left(32);
  if (name.isEmpty()) name = "device";
  const QString base =
      QString("%1-%2-%3").arg(backend(), name, QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss"));
  QString path = QDir(folder).filePath(base + ".pcd");
  for (int i = 2; QFileInfo::exists(path); ++i) path = QDir(folder).filePath(QString("%1-%2.pcd").arg(base).arg(i));
  return path;
}

void CaptureDialog::followGrabFolder() {
  // A folder the operator typed or chose stays; the suggestion follows the grabs.
  if (ui_->recordFolder->text() != suggested_record_folder_) return;
  ui_->recordFolder->setText(suggestRecordingFolder());
  suggested_record_folder_ = ui_->recordFolder->text();
}

QString CaptureDialog::suggestRecordingFolder() const {
  const QString parent =
      ui_->captureFolder->text().trimmed().isEmpty() ? defaultCaptureFolder() : ui_->captureFolder->text().trimmed();
  const QString base = QDir(parent).filePath("recording-" + QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss"));
  QString path = base;
  for (int i = 2; QFileInfo::exists(path); ++i) path = QString("%1-%2").arg(base).arg(i);
  return path;
}

void CaptureDialog::toggleRecording() {
  if (feed_ && feed_->recording()) {
    finishRecording(QString());
    return;
  }
  const QString folder = ui_->recordFolder->text().trimmed();
  if (folder.isEmpty()) {
    reportError(tr("Choose a folder for the recording."));
    return;
  }
  // A folder with files: an old recording is replaced only when confirmed; any
  // other files are never touched (the feed refuses them with its message).
  bool replace = false;
  const QDir dir(QDir::cleanPath(folder));
  if (dir.exists() && !dir.isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden) &&
      CaptureFeed::holdsRecording(folder)) {
    QMessageBox box(QMessageBox::Question, tr("Replace the recording?"),
                    tr("The folder %1 already holds a recording. Replace it with the new one? (The old one "
                       "stays until the new recording is stopped and put in its place.)")
                        .arg(QDir::toNativeSeparators(folder)),
                    QMessageBox::Yes | QMessageBox::Cancel, this);
    box.setObjectName("replaceRecordingBox");
    box.setDefaultButton(QMessageBox::Cancel);
    if (box.exec() != QMessageBox::Yes) {
      showMessage(tr("Not recording: the recording in %1 was kept.").arg(folder), false);
      return;
    }
    replace = true;
  }
  beginRecording(folder, replace);
}

void CaptureDialog::beginRecording(const QString& folder, bool replace) {
  if (!ensureFeed([this, folder, replace] { beginRecording(folder, replace); })) return;
  QDir().mkpath(QFileInfo(QDir::cleanPath(folder)).absolutePath());  // a new folder needs its parent
  try {
    feed_->startRecording(folder, replace);
  } catch (const Error& e) {
    reportError(tr("Not recording: %1").arg(qs(e.what())));
    return;
  }
  record_folder_ = folder;
  ui_->recordStatus->setText(tr("Recording into %1").arg(folder));
  if (!feed_->running()) start();
  updateButtons();
}

void CaptureDialog::finishRecording(const QString& why) {
  if (!feed_ || !feed_->recording()) return;
  try {
    const std::size_t n = feed_->stopRecording();
    QString text = n ? tr("Recorded %1 into %2").arg(framesText(n), record_folder_) : tr("Nothing was recorded");
    if (!why.isEmpty()) text += tr(" (%1)").arg(why);
    ui_->recordStatus->setText(text);
    emit logMessage(LogLevel::Info, tr("Capture: %1").arg(text));
    if (n) {
      ui_->recordFolder->setText(suggestRecordingFolder());
      suggested_record_folder_ = ui_->recordFolder->text();
    }
  } catch (const Error& e) {
    reportError(tr("The recording could not be put in place: %1").arg(qs(e.what())));
  }
  updateButtons();
}

}  // namespace seamline::app
