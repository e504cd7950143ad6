#pragma once
// Export the colour-seam path: which frame, which file. It only collects the
// request; the workbench writes the path file (atomically).
#include <QDialog>

#include <memory>

namespace Ui {
class PathExportDialog;
}

namespace seamline::app {

class Session;

class PathExportDialog : public QDialog {
  Q_OBJECT
 public:
  explicit PathExportDialog(const Session& session, QWidget* parent = nullptr);
  ~PathExportDialog() override;
  QString path() const;
  bool robotFrame() const;
  void setPath(const QString& path);
  void setRobotFrame(bool robot);
  void accept() override;

 private:
  std::unique_ptr<Ui::PathExportDialog> ui_;
};

}  // namespace seamline::app
