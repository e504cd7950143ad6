#include "app/capture_feed.h"

#include <QDir>
#include <QFileInfo>
#include <QMetaObject>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <thread>

#include "capture/capture_worker.h"
#include "capture/frame_pacer.h"
#include "capture/playback/recording.h"
#include "core/cloud_io.h"
#include "core/errors.h"
#include "core/output_set.h"

namespace seamline::app {

namespace {

// Google's Turbo colour map (polynomial fit), t in [0, 1]: dark blue to dark red,
// evenly bright in the middle, so depth steps read in both directions.
QRgb turbo(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double r =
      0.13572138 + t * (4.61539260 + t * (-42.66032258 + t * (132.13108234 + t * (-152.94239396 + t * 59.28637943))));
  const double g =
      0.09140261 + t * (2.19418839 + t * (4.84296658 + t * (-14.18503333 + t * (4.27729857 + t * 2.82956604))));
  const double b =
      0.10667330 + t * (12.64194608 + t * (-60.58204836 + t * (110.36276771 + t * (-89.90310912 + t * 27.34824973))));
  auto c = [](double v) { return static_cast<int>(std::lround(255 * std::clamp(v, 0.0, 1.0))); };
  return qRgb(c(r), c(g), c(b));
}

// Sources that return a frame at once (the simulator, a recording) would run as
// fast as a core allows: this wrapper paces them, a recording at its recorded
// pace and the rest at the mode's rate (capture::FramePacer). A real sensor's
// grab waits for its frame anyway, so the wait here is then zero. It also tells
// the end of a recording from a failure, which the worker's error callback does not.
class PacedSource : public capture::CaptureSource {
 public:
  PacedSource(std::unique_ptr<capture::CaptureSource> inner, int fps, std::shared_ptr<std::atomic<bool>> ended)
      : inner_(std::move(inner)),
        pacer_(fps > 0 ? std::chrono::microseconds(1000000 / fps) : std::chrono::microseconds(0),
               inner_->replaysRecordedTime()),
        ended_(std::move(ended)) {}
  std::string backend() const override { return inner_->backend(); }
  std::vector<capture::DeviceInfo> listDevices() override { return inner_->listDevices(); }
  void open(const std::string& uri) override { inner_->open(uri); }
  std::vector<capture::VideoMode> videoModes() const override { return inner_->videoModes(); }
  void setVideoMode(const capture::VideoMode& mode) override { inner_->setVideoMode(mode); }
  void start() override {
    inner_->start();
    pacer_.restart();
  }
  capture::GrabResult grab(capture::RgbdFrame& frame) override {
    capture::GrabResult r = inner_->grab(frame);
    if (!r.ok && r.end) *ended_ = true;
    if (r.ok) std::this_thread::sleep_until(pacer_.due(frame.timestamp_us, std::chrono::steady_clock::now()));
    return r;
  }
  void stop() override { inner_->stop(); }

 private:
  std::unique_ptr<capture::CaptureSource> inner_;
  capture::FramePacer pacer_;
  std::shared_ptr<std::atomic<bool>> ended_;
};

}  // namespace

CapturePreview makeCapturePreview(const capture::RgbdFrame& f, const capture::CloudOptions& options,
                                  std::size_t points) {
  const PointCloud full = capture::frameToCloud(f, options);  // checks the frame's layout first
  CapturePreview p;
  if (!f.color.empty()) {
    const capture::Intrinsics& c = f.color_intrinsics;
    p.color = QImage(c.width, c.height, QImage::Format_RGB888);
    static_assert(sizeof(Rgb) == 3, "Rgb is three bytes, as a row of RGB888");
    for (int v = 0; v < c.height; ++v)
      std::memcpy(p.color.scanLine(v), f.color.data() + static_cast<std::size_t>(v) * c.width,
                  static_cast<std::size_t>(c.width) * 3);
  }

  // The colour scale spans the 2nd to the 98th percentile of the depths kept, so
  // one flying pixel or the far wall does not flatten the part into one colour.
  const capture::Intrinsics& d = f.depth_intrinsics;
  const double clip = options.clip_distance;
  std::vector<std::uint16_t> kept;
  kept.reserve(f.depth.size() / 4 + 1);
  for (std::size_t i = 0; i < f.depth.size(); i += 4)
    if (f.depth[i] && !(clip > 0 && f.depth[i] * f.depth_scale > clip)) kept.push_back(f.depth[i]);
  if (!kept.empty()) {
    auto pct = [&](double q) {
      const std::size_t k = static_cast<std::size_t>(q * (kept.size() - 1));
      std::nth_element(kept.begin(), kept.begin() + static_cast<std::ptrdiff_t>(k), kept.end());
      return kept[k] * f.depth_scale;
    };
    p.near_m = pct(0.02);
    p.far_m = pct(0.98);
  }
  if (p.far_m <= p.near_m) p.far_m = p.near_m + 0.01;
  p.depth = QImage(d.width, d.height, QImage::Format_RGB32);
  const QRgb none = qRgb(0, 0, 0), clipped = qRgb(70, 70, 70);
  for (int v = 0; v < d.height; ++v) {
    auto* row = reinterpret_cast<QRgb*>(p.depth.scanLine(v));
    const std::uint16_t* in = f.depth.data() + static_cast<std::size_t>(v) * d.width;
    for (int u = 0; u < d.width; ++u) {
      const double z = in[u] * f.depth_scale;
      row[u] = in[u] == 0 ? none : (clip > 0 && z > clip) ? clipped : turbo((p.far_m - z) / (p.far_m - p.near_m));
    }
  }

  // A regular grid of the organized cloud: Mesa's software renderer draws a few
  // ten thousand points at the sensor's rate, not a whole VGA frame.
  p.valid_points = countFinite(full);
  auto cloud = std::make_shared<PointCloud>();
  const std::size_t step = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(std::sqrt(double(full.size()) / std::max<std::size_t>(points, 1)))));
  const std::size_t w = std::max<std::size_t>(full.width, 1), h = full.height;
  const bool color = full.hasColor();
  for (std::size_t v = 0; v < h; v += step)
    for (std::size_t u = 0; u < w; u += step) {
      const std::size_t i = v * w + u;
      if (i >= full.size()) continue;
      cloud->points.push_back(full.points[i]);
      if (color) cloud->colors.push_back(full.colors[i]);
    }
  cloud->width = static_cast<std::uint32_t>((w + step - 1) / step);
  cloud->height = cloud->width ? static_cast<std::uint32_t>(cloud->points.size() / cloud->width) : 0;
  if (static_cast<std::size_t>(cloud->width) * cloud->height != cloud->points.size()) {
    cloud->width = static_cast<std::uint32_t>(cloud->points.size());
    cloud->height = 1;
  }
  cloud->sensor_origin = full.sensor_origin;
  p.cloud = std::move(cloud);
  return p;
}

// What the worker thread and the UI thread share. The worker holds it through
// its callbacks, so it outlives the feed's own members while they are torn down.
struct CaptureFeed::Shared {
  std::mutex mutex;  // everything below but the counters and the recorder
  capture::CloudOptions cloud;
  std::size_t preview_points = 30000;
  // Two stages: the UI thread shows one preview while the worker makes the next
  // into the slot; a frame that finds the slot still full is dropped unmade.
  bool slot_full = false;  // a finished preview waits for the UI thread
  CapturePreview slot;
  int grab_target = 0;  // > 0 while a grab collects frames
  std::vector<capture::RgbdFrame> grab_frames;
  bool grab_ready = false;

  std::mutex record_mutex;  // held while a frame is written: stopRecording() waits for it
  std::unique_ptr<capture::Recorder> recorder;
  std::unique_ptr<OutputSet> outputs;  // the recording folder until it is committed
  std::string record_folder;
  std::atomic<std::size_t> recorded{0};

  std::atomic<std::uint64_t> source_frames{0}, shown{0}, dropped{0};
  std::shared_ptr<std::atomic<bool>> ended = std::make_shared<std::atomic<bool>>(false);
};

CaptureFeed::CaptureFeed(std::unique_ptr<capture::CaptureSource> source, int fps, QObject* parent)
    : QObject(parent), shared_(std::make_shared<Shared>()) {
  auto paced = std::make_unique<PacedSource>(std::move(source), fps, shared_->ended);
  std::shared_ptr<Shared> shared = shared_;
  // Runs on the worker thread. A throw ends the run and is reported as its error.
  auto onFrame = [this, shared](const capture::RgbdFrame& frame) {
    ++shared->source_frames;
    {
      std::lock_guard<std::mutex> lock(shared->record_mutex);
      if (shared->recorder) {
        shared->recorder->write(frame);
        ++shared->recorded;
      }
    }
    bool grabDone = false, pending = false;
    capture::CloudOptions options;
    std::size_t points = 0;
    {
      std::lock_guard<std::mutex> lock(shared->mutex);
      if (shared->grab_target > 0) {
        shared->grab_frames.push_back(frame);
        if (static_cast<int>(shared->grab_frames.size()) >= shared->grab_target) {
          shared->grab_target = 0;
          shared->grab_ready = true;
          grabDone = true;
        }
      }
      pending = shared->slot_full;
      options = shared->cloud;
      points = shared->preview_points;
    }
    if (grabDone)
      QMetaObject::invokeMethod(
          this, [this] { emit grabbed(); }, Qt::QueuedConnection);
    if (pending) {
      ++shared->dropped;  // the UI has not shown the last one yet
      return;
    }
    CapturePreview p = makeCapturePreview(frame, options, points);
    {
      std::lock_guard<std::mutex> lock(shared->mutex);
      shared->slot = std::move(p);
      shared->slot_full = true;
    }
    // One queued call per preview: the slot is emptied (by that call) before
    // the next preview can be put in it.
    QMetaObject::invokeMethod(
        this, [this] { deliverPreview(); }, Qt::QueuedConnection);
  };
  // Once, after the worker's loop ended (also from the worker thread).
  auto onError = [this](const std::string& message) {
    const QString text = QString::fromStdString(message);
    QMetaObject::invokeMethod(
        this, [this, text] { workerEnded(text); }, Qt::QueuedConnection);
  };
  worker_ = std::make_unique<capture::CaptureWorker>(std::move(paced), onFrame, onError);
}

CaptureFeed::~CaptureFeed() {
  // The worker first: its callbacks use this object. Queued calls still posted
  // to it are discarded with it.
  worker_.reset();
  try {
    stopRecording();
  } catch (const Error&) {
    // Nothing to tell anyone any more; the frames stay in the temporary folder,
    // which the next recording into the same place removes.
  }
}

void CaptureFeed::start() {
  if (finished_) return;
  worker_->start();
}

void CaptureFeed::stop() { worker_->stop(); }

bool CaptureFeed::running() const { return worker_->running(); }

void CaptureFeed::setCloudOptions(const capture::CloudOptions& options) {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->cloud = options;
}

void CaptureFeed::setPreviewPoints(std::size_t points) {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->preview_points = points;
}

void CaptureFeed::grab(int frames) {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->grab_frames.clear();
  shared_->grab_ready = false;
  shared_->grab_target = std::max(1, frames);
}

bool CaptureFeed::grabbing() const {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  return shared_->grab_target > 0;
}

int CaptureFeed::grabProgress() const {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  return static_cast<int>(shared_->grab_frames.size());
}

std::vector<capture::RgbdFrame> CaptureFeed::takeGrabbed() {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  if (!shared_->grab_ready) return {};
  shared_->grab_ready = false;
  return std::move(shared_->grab_frames);
}

void CaptureFeed::cancelGrab() {
  std::lock_guard<std::mutex> lock(shared_->mutex);
  shared_->grab_target = 0;
  shared_->grab_ready = false;
  shared_->grab_frames.clear();
}

bool CaptureFeed::holdsRecording(const QString& folder) {
  return QFileInfo(QDir(QDir::cleanPath(folder)).filePath("associations.txt")).isFile();
}

void CaptureFeed::startRecording(const QString& folder, bool replace) {
  if (recording()) throw Error("a recording is already running");
  const QString path = QDir::cleanPath(folder);
  // The CLI's rule, said for this dialog: never into a folder that holds files;
  // an old recording is replaced only when the operator said so.
  const QFileInfo info(path);
  if (info.exists() && info.isDir() && !QDir(path).isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden)) {
    if (!holdsRecording(path))
      throw Error("the recording folder '" + path.toStdString() +
                  "' holds other files: choose a new or empty folder (a recording never writes over them)");
    if (!replace)
      throw Error("the recording folder '" + path.toStdString() +
                  "' holds a recording: choose a new or empty folder, or confirm that it is replaced");
  }
  auto outputs = std::make_unique<OutputSet>();
  const std::string into = outputs->addFolder(path.toStdString(), "the recording folder", replace, "associations.txt");
  auto recorder = std::make_unique<capture::Recorder>(into);
  std::lock_guard<std::mutex> lock(shared_->record_mutex);
  shared_->outputs = std::move(outputs);
  shared_->recorder = std::move(recorder);
  shared_->record_folder = path.toStdString();
  shared_->recorded = 0;
}

std::size_t CaptureFeed::stopRecording() {
  std::unique_ptr<OutputSet> outputs;
  std::size_t frames = 0;
  {
    // Waits for a frame being written; no frame is written after this.
    std::lock_guard<std::mutex> lock(shared_->record_mutex);
    if (!shared_->recorder) return 0;
    frames = shared_->recorder->frames();
    shared_->recorder.reset();
    outputs = std::move(shared_->outputs);
  }
  if (frames == 0) return 0;  // the OutputSet removes its empty folder
  outputs->commit();
  return frames;
}

bool CaptureFeed::recording() const {
  std::lock_guard<std::mutex> lock(shared_->record_mutex);
  return shared_->recorder != nullptr;
}

std::size_t CaptureFeed::recordedFrames() const { return shared_->recorded.load(); }

std::uint64_t CaptureFeed::sourceFrames() const { return shared_->source_frames.load(); }
std::uint64_t CaptureFeed::shownFrames() const { return shared_->shown.load(); }
std::uint64_t CaptureFeed::droppedFrames() const { return shared_->dropped.load(); }

void CaptureFeed::deliverPreview() {
  CapturePreview p;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    if (!shared_->slot_full) return;
    p = std::move(shared_->slot);
    shared_->slot = CapturePreview{};
    // The worker makes the next preview while this one is drawn; one that is
    // ready before the drawing ends waits in the slot, and frames after it are
    // dropped until the UI thread takes it.
    shared_->slot_full = false;
  }
  ++shared_->shown;
  emit previewReady(p);
}

void CaptureFeed::workerEnded(const QString& message) {
  finished_ = true;
  bool partial = false;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    if (shared_->grab_target > 0) {
      // A recording shorter than the grab: its frames, as `capture` does; after
      // a failure none (they would not be the frames that were asked for).
      partial = shared_->ended->load() && !shared_->grab_frames.empty();
      shared_->grab_target = 0;
      shared_->grab_ready = partial;
      if (!partial) shared_->grab_frames.clear();
    }
  }
  if (shared_->ended->load()) {
    emit ended();
    if (partial) emit grabbed();
  } else {
    emit failed(message);
  }
}

}  // namespace seamline::app
