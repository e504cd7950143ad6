#pragma once
// A live capture for the workbench: one open CaptureSource run by a
// CaptureWorker. The worker thread does the per-frame work (the preview images
// and the decimated cloud, the frames of a grab, the recording); the UI thread
// gets previews by queued calls: while it draws one, the worker makes the next,
// and the frames after that one are dropped (never queued up) until the UI
// thread takes it. A source that fails, or a
// recording that ends, is reported once.
#include <QImage>
#include <QObject>
#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

#include "capture/capture_source.h"
#include "capture/frame_processing.h"

namespace seamline::capture {
class CaptureWorker;
}

namespace seamline::app {

struct CapturePreview {
  QImage color;                             // RGB888 at the colour camera's size; null without a colour stream
  QImage depth;                             // false colour, near red to far blue; black: no return, grey: clipped
  double near_m = 0, far_m = 0;             // the depths of the two ends of the colour scale
  std::shared_ptr<const PointCloud> cloud;  // the frame's cloud, decimated (organized)
  std::size_t valid_points = 0;             // of the whole frame's cloud, after the clipping distance
};

// The frame's preview (on any thread): images, and a cloud of about `points`
// points taken on a regular pixel grid. Throws Error for an inconsistent frame.
CapturePreview makeCapturePreview(const capture::RgbdFrame& frame, const capture::CloudOptions& options,
                                  std::size_t points);

class CaptureFeed : public QObject {
  Q_OBJECT
 public:
  // `source` is open and has its video mode; sources that do not wait for a
  // sensor (the simulator, a recording) are paced to `fps` frames a second.
  CaptureFeed(std::unique_ptr<capture::CaptureSource> source, int fps, QObject* parent = nullptr);
  // Stops and joins the worker, then closes the source (OpenNI2's waits for its
  // driver's threads); an unfinished recording is kept.
  ~CaptureFeed() override;

  void start();
  void stop();  // waits for the frame in progress
  bool running() const;
  // True after a failure or the end of a recording: start() would get no frame.
  bool finished() const { return finished_; }

  void setCloudOptions(const capture::CloudOptions& options);
  void setPreviewPoints(std::size_t points);

  // Collects the next `frames` frames (all of them, also when previews are
  // dropped); grabbed() says when they are in. A recording that ends first gives
  // what it had; a failure gives nothing.
  void grab(int frames);
  bool grabbing() const;
  int grabProgress() const;  // frames collected so far
  std::vector<capture::RgbdFrame> takeGrabbed();
  void cancelGrab();

  // Records every frame into `folder`, which must be new or empty, or with
  // `replace` a recording (it holds associations.txt), replaced when this one is
  // put in place; Error otherwise, and nothing started (a folder of other files
  // is never emptied, as with `capture --record --overwrite`). The frames go into
  // a temporary folder beside it, renamed into place by stopRecording().
  void startRecording(const QString& folder, bool replace = false);
  // A folder that startRecording() takes only with `replace`.
  static bool holdsRecording(const QString& folder);
  // The number of frames kept; 0 when none was recorded (nothing is left then).
  // Throws Error when the folder cannot be renamed into place.
  std::size_t stopRecording();
  bool recording() const;
  std::size_t recordedFrames() const;

  std::uint64_t sourceFrames() const;   // delivered by the source
  std::uint64_t shownFrames() const;    // previews handed to the UI
  std::uint64_t droppedFrames() const;  // previews skipped while the UI was behind

 signals:
  void previewReady(const seamline::app::CapturePreview& preview);
  void grabbed();
  // Once per run, after the worker stopped: the source's message.
  void failed(const QString& message);
  // A recording played to its end (not an error).
  void ended();

 private:
  struct Shared;
  void deliverPreview();
  void workerEnded(const QString& message);

  std::shared_ptr<Shared> shared_;
  std::unique_ptr<capture::CaptureWorker> worker_;
  bool finished_ = false;
};

}  // namespace seamline::app
