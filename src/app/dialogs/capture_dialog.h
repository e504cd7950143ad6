#pragma once
// File > Capture: a live sensor (or the simulator, or a recording) in a
// non-modal dialog. The operator chooses backend, device and video mode, sees
// the colour and depth images and a decimated 3D preview at the sensor's rate,
// grabs N frames (temporal median or concatenation) into the session, and
// records or plays back the raw frames. The engine's work runs off the UI
// thread: the frames on the capture worker (capture_feed.h), the merge as a job.
// A grabbed cloud is written as a PCD file (what the session file refers to)
// and becomes the session's cloud as one undo step: Edit > Undo puts the
// previous cloud back with its seams.
#include <QDialog>
#include <QElapsedTimer>
#include <QImage>
#include <QPointer>
#include <QTimer>

#include <deque>
#include <functional>
#include <memory>

#include "app/capture_feed.h"
#include "app/jobs/job_gate.h"
#include "app/session.h"
#include "app/source_opener.h"
#include "app/workbench.h"

namespace Ui {
class CaptureDialog;
}

namespace seamline::app {

class RobotPoseGrabs;
class SceneView;

class CaptureDialog : public QDialog {
  Q_OBJECT
 public:
  // A grabbed cloud replaces the session's as one undo step.
  CaptureDialog(Workbench* workbench, QWidget* parent = nullptr);
  ~CaptureDialog() override;

  Ui::CaptureDialog* ui() { return ui_.get(); }
  SceneView* previewView() { return view_; }
  // The robot poses' box: grabs placed in the robot base and merged.
  RobotPoseGrabs* robotPoses() { return poses_; }
  // The running (or paused) capture; null when none was started since the
  // source was last chosen.
  CaptureFeed* feed() { return feed_.get(); }
  // The message line: what went wrong, or what was done.
  QString message() const;
  bool messageIsError() const { return message_is_error_; }
  // Frames a second shown in the preview and delivered by the source, over the
  // last two seconds (0 while stopped).
  double previewRate() const { return preview_fps_; }
  double sourceRate() const { return source_fps_; }
  // The backend and device the next start opens.
  QString backend() const;
  QString device() const;
  void setBackend(const QString& backend);
  void setDevice(const QString& device);
  // The chosen source is being opened (off the UI thread: a device takes 1-2 s).
  bool opening() const { return opener_ && opener_->busy(); }

 signals:
  void logMessage(seamline::app::LogLevel level, const QString& text);
  // A grab ended: `path` was written and opened in the session (`opened`); empty
  // `path` when the grab failed.
  void grabFinished(bool opened, const QString& path);

 protected:
  void hideEvent(QHideEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void populateBackends();
  void setUpRobotPoses();
  void backendChanged();
  void refreshDevices();
  void deviceEdited();
  // Opens the chosen source off the UI thread; sourceOpened() takes the result.
  void prepareSource();
  void sourceOpened(OpenResult result);
  void resolutionChanged();
  void start();
  void stop();
  // A feed of the prepared source; false when there is none yet. While the
  // source is being opened, `retry` runs once it is (the Start, Grab or Record
  // that asked), so an operator's click is not lost to a slow device.
  bool ensureFeed(std::function<void()> retry = {});
  void beginRecording(const QString& folder, bool replace);
  void grabFrames();  // not grab(): that is QWidget::grab, the picture of the widget
  void framesGrabbed();
  void openInSession(const QString& path, const QString& summary, std::shared_ptr<const PointCloud> cloud);
  void toggleRecording();
  void finishRecording(const QString& why);
  void feedFailed(const QString& message);
  void feedEnded();
  void showPreview(const CapturePreview& preview);
  void updateRate();
  void updateButtons();
  void dropFeed();
  void releaseSource();
  void showMessage(const QString& text, bool error);
  void reportError(const QString& text);
  void showImages();
  QString nextCapturePath(QString* error) const;
  QString suggestRecordingFolder() const;
  // A new grab folder: the recording folder suggested in it too, unless the
  // operator chose one.
  void followGrabFolder();
  capture::CaptureOptions captureOptions() const;
  capture::CloudOptions cloudOptions() const;
  capture::VideoMode chosenMode() const;

  std::unique_ptr<Ui::CaptureDialog> ui_;
  QPointer<Workbench> workbench_;
  SceneView* view_ = nullptr;
  RobotPoseGrabs* poses_ = nullptr;
  Session preview_session_;  // the 3D preview's own document, never the workbench's
  bool preview_camera_set_ = false;
  // The source opened for the chosen device (its video modes listed), until a start hands it to a feed.
  std::unique_ptr<capture::CaptureSource> prepared_;
  std::unique_ptr<CaptureFeed> feed_;
  std::unique_ptr<SourceOpener> opener_;
  std::function<void()> after_open_;  // what waits for the source being opened
  JobGate jobs_;  // the merge of grabbed frames (the dialog's own: a grab does not wait for a detection)
  QTimer rate_timer_, prepare_timer_;
  QElapsedTimer clock_;  // since the start, for the rates
  // The counters sampled every half second over the last two: the rates of
  // that window (a one-second window jumps by a frame's worth either way).
  struct RateSample {
    qint64 ms;
    std::uint64_t shown, source;
  };
  std::deque<RateSample> rate_samples_;
  double preview_fps_ = 0, source_fps_ = 0;
  QImage color_image_, depth_image_;
  bool message_is_error_ = false;
  QString record_folder_;            // the folder being recorded into
  QString suggested_record_folder_;  // what the Record folder field was last set to by the dialog
  int grab_frames_ = 0;              // frames asked for by the grab in progress (0: none)
};

}  // namespace seamline::app
