#include "app/commands/set_calibration_command.h"

namespace seamline::app {

SetCalibrationCommand::SetCalibrationCommand(Session* session, std::optional<calib::CalibrationFile> after,
                                             const QString& after_path, const QString& text)
    : QUndoCommand(text),
      session_(session),
      before_(session->calibration()),
      after_(std::move(after)),
      before_path_(session->calibrationPath()),
      after_path_(after_path) {}

}  // namespace seamline::app
