#pragma once
// Runs a CaptureSource on a worker thread for a live preview: frames go to a
// callback on that thread, start and stop at any time, and a failing device is
// reported once through the error callback (then the worker stops by itself).
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "capture/capture_source.h"

namespace seamline::capture {

class CaptureWorker {
 public:
  using FrameCallback = std::function<void(const RgbdFrame&)>;
  using ErrorCallback = std::function<void(const std::string&)>;

  // The source must be open.
  CaptureWorker(std::unique_ptr<CaptureSource> source, FrameCallback onFrame, ErrorCallback onError);
  ~CaptureWorker();
  CaptureWorker(const CaptureWorker&) = delete;
  CaptureWorker& operator=(const CaptureWorker&) = delete;

  void start();  // no-op when running
  void stop();   // waits for the thread; no-op when stopped
  bool running() const { return running_.load(); }
  std::uint64_t frames() const { return frames_.load(); }

 private:
  void loop();

  std::unique_ptr<CaptureSource> source_;
  FrameCallback onFrame_;
  ErrorCallback onError_;
  std::thread thread_;
  std::mutex control_;
  std::atomic<bool> stopRequested_{false}, running_{false};
  std::atomic<std::uint64_t> frames_{0};
};

}  // namespace seamline::capture
