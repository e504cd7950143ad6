#pragma once
// The sensor-to-robot calibration in the workbench: Horn's method off the UI
// thread, and the session's calibration applied, loaded or cleared, each one
// undo step (exports and the robot axes follow it back and forth).
#include <QObject>
#include <QString>

#include <optional>
#include <vector>

#include "calib/calibration_file.h"
#include "calib/horn.h"

namespace seamline::app {

class JobGate;
class Notices;
class Session;

class CalibrationJobs : public QObject {
  Q_OBJECT
 public:
  CalibrationJobs(Session* session, JobGate* gate, Notices* notices, QObject* parent = nullptr);

  // The calibration of `pairs`, off the UI thread; the result (or the reason)
  // comes with computed().
  void compute(const std::vector<calib::PointPair>& pairs, const calib::CalibrationOptions& options);
  const std::optional<calib::CalibrationFile>& lastComputed() const { return computed_; }
  // Undoable: the calibration becomes the session's. `source`: the file it was
  // saved to or loaded from (may be empty).
  void apply(const calib::CalibrationFile& calibration, const QString& source);

 public slots:
  // Undoable; false (with the reason shown) when the file cannot be read.
  bool load(const QString& path);
  // Undoable.
  void clear();

 signals:
  void computed(bool ok, const QString& why);

 private:
  Session* session_;
  JobGate* gate_;
  Notices* notices_;
  std::optional<calib::CalibrationFile> computed_;
};

}  // namespace seamline::app
