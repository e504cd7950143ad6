#include "core/progress.h"

#include "core/errors.h"

namespace seamline {

void Progress::report(double fraction, const std::string& stage) {
  throwIfCancelled();
  if (callback_) callback_(fraction < 0 ? 0 : (fraction > 1 ? 1 : fraction), stage);
}

void Progress::throwIfCancelled() const {
  if (cancelled_.load()) throw CancelledError();
}

}  // namespace seamline
