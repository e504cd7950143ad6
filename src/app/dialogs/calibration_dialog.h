#pragma once
// The calibration dialog (non-modal: the operator clicks control points in the
// view while it is open): the table of control-point pairs in mm, picking a
// sensor point that snaps to a corner or line end, CSV import and export,
// Compute through the workbench (off the UI thread), R as a matrix, a
// quaternion and an axis-angle, T, the residual table with the leave-one-out
// errors and the flagged pair, warnings, YAML save and load, apply to the session.
#include <QDialog>

#include <memory>
#include <optional>
#include <vector>

#include "calib/calibration_file.h"
#include "calib/horn.h"

namespace Ui {
class CalibrationDialog;
}

namespace seamline::app {

class SceneView;
class Workbench;

class CalibrationDialog : public QDialog {
  Q_OBJECT
 public:
  CalibrationDialog(Workbench* workbench, SceneView* view, QWidget* parent = nullptr);
  ~CalibrationDialog() override;
  Ui::CalibrationDialog* ui() { return ui_.get(); }

  // The table's pairs in metres. Throws Error naming the row and column of a
  // cell that is not a number.
  std::vector<calib::PointPair> pairs() const;
  void setPairs(const std::vector<calib::PointPair>& pairs);
  // The last computed or loaded calibration.
  const std::optional<calib::CalibrationFile>& result() const { return result_; }

  // What the buttons do (the file buttons ask for the file first). False, with
  // the reason shown in the dialog, on failure.
  bool importCsv(const QString& path);
  bool exportCsv(const QString& path);
  bool loadYaml(const QString& path);
  bool saveYaml(const QString& path);
  void compute();
  void applyToSession();
  // The message under the table (a pick's snap, an error).
  QString note() const;

 signals:
  void computed(bool ok);

 private:
  void setUpTables();
  void connectPairs();
  void connectFiles();
  void connectJobs();
  void addRow(const calib::PointPair& pair);
  void showResult();
  void showNote(const QString& text, bool error);
  void picked(qint64 index, const Eigen::Vector3d& point, const QPoint& pixel);

  std::unique_ptr<Ui::CalibrationDialog> ui_;
  Workbench* workbench_;
  SceneView* view_;
  std::optional<calib::CalibrationFile> result_;
  QString result_path_;  // the YAML it was loaded from or saved to
};

}  // namespace seamline::app
