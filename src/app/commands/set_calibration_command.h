#pragma once
// A calibration applied to the session, loaded from a file or cleared, as one
// undo step: exports and the robot axes follow it back and forth.
#include <QUndoCommand>

#include <optional>

#include "app/session.h"

namespace seamline::app {

class SetCalibrationCommand : public QUndoCommand {
 public:
  SetCalibrationCommand(Session* session, std::optional<calib::CalibrationFile> after, const QString& after_path,
                        const QString& text);
  void undo() override { session_->setCalibration(before_, before_path_, UndoAccess()); }
  void redo() override { session_->setCalibration(after_, after_path_, UndoAccess()); }

 private:
  Session* session_;
  std::optional<calib::CalibrationFile> before_, after_;
  QString before_path_, after_path_;
};

}  // namespace seamline::app
