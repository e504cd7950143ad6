#include "app/dialogs/capture_dialog.h"

#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHideEvent>
#include <QLineEdit>
#include <QMessageBox>
#include <QPixmap>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QVBoxLayout>

#include <utility>

#include "app/dialogs/capture_text.h"
#include "app/dialogs/robot_pose_grabs.h"
#include "app/view/scene_view.h"
#include "capture/frame_processing.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "core/progress.h"
#include "ui_capture_dialog.h"

namespace seamline::app {

using namespace capture_text;

namespace {

// About this many points in the 3D preview: Mesa's software renderer draws them
// at the sensor's rate in a view of this size (the frame's cloud has 300 k).
constexpr std::size_t kPreviewPoints = 30000;
constexpr int kMaxPlaybackFolders = 8;

QString backendLabel(const QString& backend) {
  if (backend == "openni2") return QObject::tr("OpenNI2 (Kinect, Xtion)");
  if (backend == "realsense") return QObject::tr("RealSense D400");
  if (backend == "freenect") return QObject::tr("Kinect v1 (libfreenect)");
  if (backend == "sim") return QObject::tr("Simulated sensor");
  if (backend == "playback") return QObject::tr("Recording (playback)");
  return backend;  // a backend this dialog does not know by name yet works all the same
}

void putImage(QLabel* label, const QImage& image, const QString& none) {
  if (image.isNull()) {
    label->setPixmap(QPixmap());
    label->setText(none);
    return;
  }
  // Whole pixels when the label is at least twice the image: a depth map
  // smoothed by interpolation would show depths that were not measured.
  const QSize room = label->contentsRect().size();
  const bool blocky = room.width() >= 2 * image.width() && room.height() >= 2 * image.height();
  label->setPixmap(QPixmap::fromImage(
      image.scaled(room, Qt::KeepAspectRatio, blocky ? Qt::FastTransformation : Qt::SmoothTransformation)));
}

}  // namespace

CaptureDialog::CaptureDialog(Workbench* workbench, QWidget* parent)
    : QDialog(parent), ui_(std::make_unique<Ui::CaptureDialog>()), workbench_(workbench) {
  ui_->setupUi(this);
  setObjectName("captureDialog");
  setModal(false);
  setSizeGripEnabled(true);
  // The images follow the label, never the other way round (a pixmap would grow
  // its label, and the next frame's pixmap with it).
  for (QLabel* l : {ui_->colorImage, ui_->depthImage}) l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);
  view_ = new SceneView(&preview_session_, ui_->cloudHolder);
  auto* holder = new QVBoxLayout(ui_->cloudHolder);
  holder->setContentsMargins(0, 0, 0, 0);
  holder->addWidget(view_);
  setUpRobotPoses();

  ui_->merge->addItem(tr("Temporal median"), "median");
  ui_->merge->addItem(tr("Concatenation"), "concat");
  QSettings settings;
  ui_->frames->setValue(settings.value("capture/frames", 5).toInt());
  ui_->merge->setCurrentIndex(std::max(0, ui_->merge->findData(settings.value("capture/merge", "median"))));
  ui_->clip->setValue(settings.value("capture/clip", 0.0).toDouble());
  ui_->captureFolder->setText(settings.value("capture/folder", defaultCaptureFolder()).toString());
  ui_->recordFolder->setText(suggestRecordingFolder());
  suggested_record_folder_ = ui_->recordFolder->text();

  connect(ui_->backend, QOverload<int>::of(&QComboBox::currentIndexChanged), this, &CaptureDialog::backendChanged);
  connect(ui_->device, &QComboBox::editTextChanged, this, &CaptureDialog::deviceEdited);
  connect(ui_->refresh, &QToolButton::clicked, this, &CaptureDialog::refreshDevices);
  connect(ui_->browsePlayback, &QPushButton::clicked, this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Recording to play back"), device());
    if (!folder.isEmpty()) setDevice(folder);
  });
  connect(ui_->resolution, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &CaptureDialog::resolutionChanged);
  connect(ui_->clip, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this](double clip) {
    QSettings().setValue("capture/clip", clip);
    if (feed_) feed_->setCloudOptions(cloudOptions());
  });
  connect(ui_->startButton, &QPushButton::clicked, this, &CaptureDialog::start);
  connect(ui_->stopButton, &QPushButton::clicked, this, &CaptureDialog::stop);
  connect(ui_->frames, QOverload<int>::of(&QSpinBox::valueChanged), this, [this](int n) {
    QSettings().setValue("capture/frames", n);
    updateButtons();
  });
  connect(ui_->merge, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this] { QSettings().setValue("capture/merge", ui_->merge->currentData()); });
  connect(ui_->captureFolder, &QLineEdit::editingFinished, this, [this] {
    QSettings().setValue("capture/folder", ui_->captureFolder->text().trimmed());
    followGrabFolder();
  });
  connect(ui_->browseCapture, &QToolButton::clicked, this, [this] {
    const QString folder =
        QFileDialog::getExistingDirectory(this, tr("Folder for grabbed clouds"), ui_->captureFolder->text());
    if (folder.isEmpty()) return;
    ui_->captureFolder->setText(folder);
    QSettings().setValue("capture/folder", folder);
    followGrabFolder();
  });
  connect(ui_->browseRecord, &QToolButton::clicked, this, [this] {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("A new or empty folder for the recording"),
                                                             QFileInfo(ui_->recordFolder->text()).absolutePath());
    if (!folder.isEmpty()) ui_->recordFolder->setText(folder);
  });
  connect(ui_->grabButton, &QPushButton::clicked, this, &CaptureDialog::grabFrames);
  connect(ui_->recordButton, &QPushButton::clicked, this, &CaptureDialog::toggleRecording);
  connect(ui_->buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  rate_timer_.setInterval(500);
  connect(&rate_timer_, &QTimer::timeout, this, &CaptureDialog::updateRate);
  // A device typed by hand is opened once the typing pauses, not at every key.
  prepare_timer_.setSingleShot(true);
  prepare_timer_.setInterval(400);
  connect(&prepare_timer_, &QTimer::timeout, this, &CaptureDialog::prepareSource);

  opener_ = std::make_unique<SourceOpener>([this](OpenResult r) { sourceOpened(std::move(r)); });
  populateBackends();
  updateButtons();
}

// Below the grab box: grabs placed by robot poses instead of opened one by one.
void CaptureDialog::setUpRobotPoses() {
  poses_ = new RobotPoseGrabs(workbench_, &jobs_, this);
  // A merge of the robot poses' grabs holds the grab button as a merge of frames does.
  connect(&jobs_, &JobGate::started, this, &CaptureDialog::updateButtons);
  ui_->controlsLayout->insertWidget(ui_->controlsLayout->indexOf(ui_->grabBox) + 1, poses_);
  connect(poses_, &RobotPoseGrabs::finished, this, [this](bool ok, const QString& text) {
    emit logMessage(ok ? LogLevel::Info : LogLevel::Warning, tr("Capture: %1").arg(text));
    showMessage(text, !ok);
    updateButtons();
  });
}

CaptureDialog::~CaptureDialog() {
  // An open in progress first (it ends on its own: a driver's open cannot be
  // interrupted), the feed next (its worker calls into this dialog), then the
  // view, which observes the preview's session: a member, gone before the child widgets.
  opener_.reset();
  feed_.reset();
  prepared_.reset();
  delete view_;
  view_ = nullptr;
}

QString CaptureDialog::message() const { return ui_->message->text(); }
QString CaptureDialog::backend() const { return ui_->backend->currentData().toString(); }
QString CaptureDialog::device() const { return ui_->device->currentText().trimmed(); }

void CaptureDialog::setBackend(const QString& backend) {
  const int i = ui_->backend->findData(backend);
  if (i >= 0) ui_->backend->setCurrentIndex(i);
}

void CaptureDialog::setDevice(const QString& device) { ui_->device->setEditText(device); }

void CaptureDialog::populateBackends() {
  {
    QSignalBlocker block(ui_->backend);
    ui_->backend->clear();
    for (const auto& b : capture::availableBackends()) ui_->backend->addItem(backendLabel(qs(b)), qs(b));
    const int remembered = ui_->backend->findData(QSettings().value("capture/backend", "sim"));
    ui_->backend->setCurrentIndex(std::max(0, remembered));
  }
  backendChanged();
}

void CaptureDialog::backendChanged() {
  dropFeed();
  releaseSource();
  const QString b = backend();
  QSettings().setValue("capture/backend", b);
  const bool playback = b == "playback";
  ui_->browsePlayback->setVisible(playback);
  ui_->deviceLabel->setText(playback ? tr("Folder") : b == "sim" ? tr("Scene") : tr("Device"));
  ui_->device->lineEdit()->setPlaceholderText(playback ? tr("a recording folder")
                                              : b == "openni2"
                                                  ? tr("empty: the first; Dummy: the test device; or an .oni file")
                                              : b == "freenect" ? tr("empty: the first Kinect")
                                                                : QString());
  refreshDevices();
}

void CaptureDialog::refreshDevices() {
  dropFeed();
  releaseSource();
  showMessage(QString(), false);
  const QString b = backend();
  const QString remembered = QSettings().value("capture/device/" + b).toString();
  {
    QSignalBlocker block(ui_->device);
    ui_->device->clear();
    if (b == "playback") {
      ui_->device->addItems(QSettings().value("capture/playbackFolders").toStringList());
    } else {
      try {
        auto source = capture::makeCaptureSource(b.toStdString(), captureOptions());
        for (const auto& d : source->listDevices()) {
          ui_->device->addItem(qs(d.uri));
          ui_->device->setItemData(ui_->device->count() - 1, qs(d.name), Qt::ToolTipRole);
        }
      } catch (const Error& e) {
        reportError(tr("Cannot list the devices of %1: %2").arg(backendLabel(b), qs(e.what())));
      }
    }
    const int i = ui_->device->findText(remembered);
    if (i >= 0)
      ui_->device->setCurrentIndex(i);
    else if (!remembered.isEmpty())
      ui_->device->setEditText(remembered);
    else if (ui_->device->count() > 0)
      ui_->device->setCurrentIndex(0);
  }
  deviceEdited();
  prepareSource();
}

void CaptureDialog::deviceEdited() {
  // Another device: what runs or is open belongs to the old one.
  dropFeed();
  releaseSource();
  const int i = ui_->device->findText(device());
  ui_->deviceName->setText(i >= 0 ? ui_->device->itemData(i, Qt::ToolTipRole).toString() : QString());
  prepare_timer_.start();
  updateButtons();
}

void CaptureDialog::prepareSource() {
  prepare_timer_.stop();
  // A Start, Grab or Record that waits for the source waits for this one.
  std::function<void()> pending = std::exchange(after_open_, nullptr);
  releaseSource();
  const QString b = backend(), d = device();
  QSignalBlocker block(ui_->resolution);
  ui_->resolution->clear();
  ui_->resolution->setEnabled(false);
  if (b == "openni2" && d.isEmpty() && ui_->device->count() == 0) {
    reportError(
        tr("No OpenNI2 device is connected: plug one in and press Refresh, or type Dummy for OpenNI2's "
           "test device."));
    updateButtons();
    return;
  }
  if (b == "playback" && d.isEmpty()) {
    showMessage(tr("Choose a recording folder (one that seamline-cli capture --record or Record wrote)."), false);
    updateButtons();
    return;
  }
  showMessage(tr("Opening %1...").arg(d.isEmpty() ? backendLabel(b) : "'" + d + "'"), false);
  opener_->open(OpenRequest{b.toStdString(), d.toStdString(), captureOptions()});
  after_open_ = std::move(pending);
  updateButtons();
}

void CaptureDialog::sourceOpened(OpenResult r) {
  const QString b = qs(r.request.backend), d = qs(r.request.device);
  if (!r.source) {
    after_open_ = nullptr;
    reportError(tr("%1 did not open: %2").arg(d.isEmpty() ? backendLabel(b) : "'" + d + "'", qs(r.error)));
    updateButtons();
    return;
  }
  {
    const capture::VideoMode previous = chosenMode();
    QSignalBlocker block(ui_->resolution);
    ui_->resolution->clear();
    int pick = 0;
    for (const auto& m : r.modes) {
      if (m == previous) pick = ui_->resolution->count();
      ui_->resolution->addItem(qs(capture::formatVideoMode(m)), QVariantList{m.width, m.height, m.fps});
    }
    ui_->resolution->setCurrentIndex(pick);
    ui_->resolution->setEnabled(r.modes.size() > 1);
  }
  prepared_ = std::move(r.source);
  QSettings settings;
  settings.setValue("capture/device/" + b, d);
  if (b == "playback") {
    QStringList folders = settings.value("capture/playbackFolders").toStringList();
    folders.removeAll(d);
    folders.prepend(d);
    while (folders.size() > kMaxPlaybackFolders) folders.removeLast();
    settings.setValue("capture/playbackFolders", folders);
  }
  showMessage(QString(), false);
  updateButtons();
  if (auto retry = std::exchange(after_open_, nullptr)) retry();
}

void CaptureDialog::resolutionChanged() {
  // The mode is set on a source before its first start (OpenNI2 cannot restart
  // its streams): a running preview starts again on a fresh source.
  if (!feed_) return;
  const bool wasRunning = feed_->running();
  dropFeed();
  prepareSource();
  if (wasRunning) start();
}

capture::CaptureOptions CaptureDialog::captureOptions() const {
  capture::CaptureOptions o;
  if (workbench_) o.sim = workbench_->session()->config().sim;  // the sim: section of the session's configuration
  if (backend() == "playback") o.input = device().toStdString();
  return o;
}

capture::CloudOptions CaptureDialog::cloudOptions() const {
  capture::CloudOptions o;
  o.clip_distance = ui_->clip->value();
  return o;
}

capture::VideoMode CaptureDialog::chosenMode() const {
  const QVariantList m = ui_->resolution->currentData().toList();
  if (m.size() != 3) return {};
  return capture::VideoMode{m[0].toInt(), m[1].toInt(), m[2].toInt()};
}

bool CaptureDialog::ensureFeed(std::function<void()> retry) {
  if (feed_ && !feed_->finished()) return true;
  // After a failure or the end of a recording the source is opened again: that
  // is how a replugged device, or a recording from its start, comes back.
  dropFeed();
  if (!prepared_) {
    if (!opener_->busy()) prepareSource();
    if (opener_->busy()) after_open_ = std::move(retry);
    return false;
  }
  const capture::VideoMode mode = chosenMode();
  try {
    if (mode.width > 0) prepared_->setVideoMode(mode);
  } catch (const Error& e) {
    reportError(qs(e.what()));
    releaseSource();
    return false;
  }
  feed_ = std::make_unique<CaptureFeed>(std::move(prepared_), mode.fps > 0 ? mode.fps : 30);
  feed_->setCloudOptions(cloudOptions());
  feed_->setPreviewPoints(kPreviewPoints);
  connect(feed_.get(), &CaptureFeed::previewReady, this, &CaptureDialog::showPreview);
  connect(feed_.get(), &CaptureFeed::grabbed, this, &CaptureDialog::framesGrabbed);
  connect(feed_.get(), &CaptureFeed::failed, this, &CaptureDialog::feedFailed);
  connect(feed_.get(), &CaptureFeed::ended, this, &CaptureDialog::feedEnded);
  preview_camera_set_ = false;  // a new source: the preview starts from its viewpoint
  rate_samples_.clear();
  return true;
}

void CaptureDialog::start() {
  if (feed_ && feed_->running()) return;
  // What the last run ended with is old news now (a grab's own line stays).
  if (grab_frames_ == 0 && !opening()) showMessage(QString(), false);
  if (!ensureFeed([this] { start(); })) return;
  feed_->start();
  clock_.start();
  rate_samples_.assign(1, RateSample{0, feed_->shownFrames(), feed_->sourceFrames()});
  rate_timer_.start();
  ui_->rate->setText(tr("Starting..."));
  updateButtons();
}

void CaptureDialog::stop() {
  if (!feed_) return;
  finishRecording(tr("the preview was stopped"));
  if (grab_frames_ > 0) {
    feed_->cancelGrab();
    grab_frames_ = 0;
    showMessage(tr("The grab was cancelled."), false);
  }
  feed_->stop();
  rate_timer_.stop();
  preview_fps_ = source_fps_ = 0;
  ui_->rate->setText(tr("Stopped after %1").arg(framesText(feed_->sourceFrames())));
  updateButtons();
}

void CaptureDialog::feedFailed(const QString& message) {
  rate_timer_.stop();
  preview_fps_ = source_fps_ = 0;
  ui_->rate->setText(tr("Stopped"));
  finishRecording(tr("the source stopped"));
  grab_frames_ = 0;
  // In the dialog, once (the worker reports a failure once): no box per frame.
  reportError(tr("The source stopped: %1. Press Start to open it again, or choose another source.").arg(message));
  updateButtons();
}

void CaptureDialog::feedEnded() {
  rate_timer_.stop();
  preview_fps_ = source_fps_ = 0;
  ui_->rate->setText(tr("Stopped"));
  finishRecording(tr("the recording ended"));
  showMessage(tr("End of the recording: %1 played. Start plays it again.").arg(framesText(feed_->sourceFrames())),
              false);
  updateButtons();
}

void CaptureDialog::showPreview(const CapturePreview& p) {
  color_image_ = p.color;
  depth_image_ = p.depth;
  showImages();
  ui_->depthLegend->setText(tr("Depth: red %1 m, blue %2 m; black: no return%3")
                                .arg(p.near_m, 0, 'f', 3)
                                .arg(p.far_m, 0, 'f', 3)
                                .arg(ui_->clip->value() > 0 ? tr("; grey: beyond the clipping distance") : QString()));
  // The operator's camera stays from frame to frame; the first frame is seen
  // from the sensor.
  if (preview_camera_set_) preview_session_.setCamera(view_->cameraState());
  preview_session_.setClouds({}, p.cloud);
  preview_camera_set_ = true;
  // Drawn now, not at the next idle moment: the next preview is made only after
  // this returns, so the rate shown is the rate drawn.
  if (view_->isVisible()) view_->renderFull();
  ui_->cloudInfo->setText(tr("%1 valid points in the frame; the 3D preview draws %2 of them")
                              .arg(p.valid_points)
                              .arg(countFinite(*p.cloud)));
}

void CaptureDialog::showImages() {
  putImage(ui_->colorImage, color_image_, tr("No colour stream"));
  putImage(ui_->depthImage, depth_image_, tr("Depth"));
}

void CaptureDialog::updateRate() {
  if (!feed_ || rate_samples_.empty()) return;
  const qint64 now = clock_.elapsed();
  const std::uint64_t shown = feed_->shownFrames(), source = feed_->sourceFrames();
  rate_samples_.push_back(RateSample{now, shown, source});
  while (rate_samples_.size() > 2 && now - rate_samples_[1].ms >= 2000) rate_samples_.pop_front();
  const RateSample& first = rate_samples_.front();
  const qint64 dt = now - first.ms;
  if (dt <= 0) return;
  preview_fps_ = double(shown - first.shown) * 1000.0 / double(dt);
  source_fps_ = double(source - first.source) * 1000.0 / double(dt);
  ui_->rate->setText(tr("Preview %1 fps, source %2 fps (%3, %4 not shown)")
                         .arg(preview_fps_, 0, 'f', 1)
                         .arg(source_fps_, 0, 'f', 1)
                         .arg(framesText(source))
                         .arg(feed_->droppedFrames()));
  if (feed_->recording())
    ui_->recordStatus->setText(tr("Recording into %1: %2").arg(record_folder_, framesText(feed_->recordedFrames())));
  if (grab_frames_ > 0)
    showMessage(tr("Grabbing: %1 of %2").arg(feed_->grabProgress()).arg(framesText(grab_frames_)), false);
}

void CaptureDialog::updateButtons() {
  const bool running = feed_ && feed_->running();
  const bool recording = feed_ && feed_->recording();
  const bool grabbing = jobs_.busy() || grab_frames_ > 0;
  ui_->startButton->setEnabled(!running);
  ui_->stopButton->setEnabled(running);
  ui_->grabButton->setEnabled(!grabbing);
  ui_->grabButton->setText(tr("Grab %1").arg(framesText(ui_->frames->value())));
  ui_->recordButton->setText(recording ? tr("Stop recording") : tr("Record"));
  ui_->recordFolder->setEnabled(!recording);
  ui_->browseRecord->setEnabled(!recording);
  // The source stays while frames are being recorded or grabbed from it.
  for (QWidget* w : {static_cast<QWidget*>(ui_->backend), static_cast<QWidget*>(ui_->device),
                     static_cast<QWidget*>(ui_->refresh), static_cast<QWidget*>(ui_->browsePlayback)})
    w->setEnabled(!recording && !grabbing);
}

void CaptureDialog::dropFeed() {
  if (!feed_) return;
  finishRecording(tr("the source was closed"));
  grab_frames_ = 0;
  rate_timer_.stop();
  feed_.reset();  // joins the worker, then closes the device (OpenNI2 waits for its driver there)
  preview_fps_ = source_fps_ = 0;
  ui_->rate->setText(tr("Stopped"));
}

void CaptureDialog::releaseSource() {
  // What was being opened belongs to the old choice too.
  opener_->cancel();
  after_open_ = nullptr;
  prepared_.reset();
}

void CaptureDialog::showMessage(const QString& text, bool error) {
  message_is_error_ = error && !text.isEmpty();
  ui_->message->setText(text);
  ui_->message->setStyleSheet(message_is_error_ ? "color: #b3261e;" : "");
}

void CaptureDialog::reportError(const QString& text) {
  showMessage(text, true);
  emit logMessage(LogLevel::Error, tr("Capture: %1").arg(text));
}

void CaptureDialog::hideEvent(QHideEvent* event) {
  // Closed: the device is let go (another program, or the next start, may want
  // it); what was being recorded is kept.
  if (!event->spontaneous()) {
    dropFeed();
    releaseSource();
  }
  QDialog::hideEvent(event);
}

void CaptureDialog::showEvent(QShowEvent* event) {
  QDialog::showEvent(event);
  if (!event->spontaneous() && !prepared_ && !feed_ && !opening()) prepareSource();
}

void CaptureDialog::resizeEvent(QResizeEvent* event) {
  QDialog::resizeEvent(event);
  showImages();
}

}  // namespace seamline::app
