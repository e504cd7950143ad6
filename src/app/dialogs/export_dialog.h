#pragma once
// Export lines: which lines, which frame, which file. It only collects the
// request; the workbench writes the file (atomically).
#include <QDialog>

#include <memory>

#include "app/line_edits.h"
#include "app/session.h"

namespace Ui {
class ExportDialog;
}

namespace seamline::app {

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  // Counts per choice are shown beside them; the robot frame needs a calibration.
  ExportDialog(const Session& session, QWidget* parent = nullptr);
  ~ExportDialog() override;
  ExportRequest request() const;
  void setPath(const QString& path);
  void setChoice(edit::LineChoice choice);
  void setRobotFrame(bool robot);

  void accept() override;

 private:
  std::unique_ptr<Ui::ExportDialog> ui_;
};

}  // namespace seamline::app
