#pragma once
// File > Export robot program: the format (RAPID, URScript, CSV, the poses
// file), the frame and the file. It only collects the request; the Poses tool
// writes the file. The robot frame without a calibration is refused here, with
// the reason, before anything is written.
#include <QDialog>

#include <memory>

#include "app/program_export.h"

namespace Ui {
class ProgramExportDialog;
}

namespace seamline::app {

class Session;

class ProgramExportDialog : public QDialog {
  Q_OBJECT
 public:
  ProgramExportDialog(const Session& session, QWidget* parent = nullptr);
  ~ProgramExportDialog() override;
  // The request without its order (the tool adds the table's).
  ProgramRequest request() const;
  void setPath(const QString& path);
  void setFormat(poses::ProgramFormat format);  // the path's extension follows
  void setRobotFrame(bool robot);
  QString refusal() const;  // why the last accept() was refused ("" when it was not)

  void accept() override;

 private:
  poses::ProgramFormat format() const;

  std::unique_ptr<Ui::ProgramExportDialog> ui_;
  bool calibrated_ = false;
};

}  // namespace seamline::app
