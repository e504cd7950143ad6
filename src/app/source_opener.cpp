#include "app/source_opener.h"

#include <exception>

#include "core/errors.h"

namespace seamline::app {

namespace {

OpenResult openSource(OpenRequest request) {
  OpenResult r;
  try {
    auto source = capture::makeCaptureSource(request.backend, request.options);
    source->open(request.device);
    r.modes = source->videoModes();
    r.source = std::move(source);
  } catch (const Error& e) {
    r.error = e.what();
  } catch (const std::exception& e) {  // a driver's own exception: a message, not the end of the program
    r.error = e.what();
  }
  r.request = std::move(request);
  return r;
}

}  // namespace

SourceOpener::SourceOpener(std::function<void(OpenResult)> done, QObject* parent)
    : QObject(parent), done_(std::move(done)) {}

SourceOpener::~SourceOpener() {
  // The queued finished() dies with this object; its source is closed here.
  if (thread_.joinable()) thread_.join();
}

void SourceOpener::open(OpenRequest request) {
  next_ = std::move(request);
  waiting_ = true;
  wanted_ = false;  // superseded, if one is running
  if (!running_) launch();
}

void SourceOpener::cancel() {
  waiting_ = false;
  wanted_ = false;
}

void SourceOpener::launch() {
  if (thread_.joinable()) thread_.join();
  OpenRequest request = std::move(next_);
  waiting_ = false;
  running_ = true;
  wanted_ = true;
  thread_ = std::thread([this, request = std::move(request)]() mutable {
    OpenResult r = openSource(std::move(request));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = std::move(r);
    }
    QMetaObject::invokeMethod(
        this, [this] { finished(); }, Qt::QueuedConnection);
  });
}

void SourceOpener::finished() {
  thread_.join();
  running_ = false;
  OpenResult r;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    r = std::move(result_);
    result_ = OpenResult{};
  }
  if (waiting_) {
    launch();  // r's source, superseded, closes as r goes
    return;
  }
  if (wanted_) done_(std::move(r));
}

}  // namespace seamline::app
