#pragma once
// Opens a capture source off the UI thread: a real device takes 1-2 s to open
// (USB enumeration, the firmware starting its streams) and the window must keep
// taking input meanwhile. One open runs at a time (a driver's open cannot be
// interrupted); a newer request waits for it and the older result is dropped,
// so only the source the operator chose last is ever delivered.
#include <QObject>

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "capture/capture_source.h"

namespace seamline::app {

struct OpenRequest {
  std::string backend;  // makeCaptureSource's names
  std::string device;   // what CaptureSource::open takes
  capture::CaptureOptions options;
};

struct OpenResult {
  OpenRequest request;
  std::unique_ptr<capture::CaptureSource> source;  // null when it did not open
  std::vector<capture::VideoMode> modes;
  std::string error;  // why not, for the user
};

class SourceOpener : public QObject {
  Q_OBJECT
 public:
  // `done` runs on the thread that owns this object, once per delivered open.
  explicit SourceOpener(std::function<void(OpenResult)> done, QObject* parent = nullptr);
  // Waits for an open in progress (its source is closed, nothing delivered).
  ~SourceOpener() override;

  void open(OpenRequest request);
  // Nothing more is delivered until the next open(); an open in progress ends on its own.
  void cancel();
  // An open is in progress or waiting.
  bool busy() const { return running_ || waiting_; }

 private:
  void launch();
  void finished();

  std::function<void(OpenResult)> done_;
  std::thread thread_;
  std::mutex mutex_;
  OpenResult result_;     // the worker's, under mutex_
  OpenRequest next_;      // the request waiting for the running open
  bool running_ = false;  // UI thread only
  bool waiting_ = false;  // next_ holds a request
  bool wanted_ = false;   // the running open's result is to be delivered
};

}  // namespace seamline::app
