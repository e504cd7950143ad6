#include "capture/capture_worker.h"

#include <exception>

namespace seamline::capture {

CaptureWorker::CaptureWorker(std::unique_ptr<CaptureSource> source, FrameCallback onFrame, ErrorCallback onError)
    : source_(std::move(source)), onFrame_(std::move(onFrame)), onError_(std::move(onError)) {}

CaptureWorker::~CaptureWorker() { stop(); }

void CaptureWorker::start() {
  std::lock_guard<std::mutex> lock(control_);
  if (thread_.joinable()) {
    if (running_.load()) return;
    thread_.join();  // it ended by itself (device failure or end of playback)
  }
  stopRequested_ = false;
  running_ = true;
  thread_ = std::thread([this] { loop(); });
}

void CaptureWorker::stop() {
  std::lock_guard<std::mutex> lock(control_);
  stopRequested_ = true;
  if (thread_.joinable()) thread_.join();
  running_ = false;
}

void CaptureWorker::loop() {
  std::string failure;
  try {
    source_->start();
    RgbdFrame frame;
    while (!stopRequested_.load()) {
      const GrabResult r = source_->grab(frame);
      if (!r.ok) {
        failure = r.error;
        break;
      }
      ++frames_;
      if (onFrame_) onFrame_(frame);
    }
    source_->stop();
  } catch (const std::exception& e) {
    failure = e.what();
  }
  running_ = false;
  if (!failure.empty() && onError_) onError_(failure);  // once: the loop has ended
}

}  // namespace seamline::capture
