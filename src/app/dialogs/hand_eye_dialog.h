#pragma once
// The hand-eye dialog (Tools > Hand-eye calibration, non-modal): the pose pairs
// (the flange in the robot base, the target in the camera) in a table, typed or
// imported from and exported to the pairs CSV of `seamline-cli handeye`, or
// found in a folder of chessboard images with their flange poses; the setup and
// the method; Compute off the UI thread; the residual table with the
// leave-one-out errors and the flagged poses; the YAML saved; the result applied
// to the session as its sensor-to-robot calibration (eye-in-hand: with the
// flange pose the session's cloud was captured from), one undo step.
#include <QDialog>

#include <optional>
#include <vector>

#include "app/jobs/hand_eye_jobs.h"
#include "calib/hand_eye.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;

namespace seamline::app {

class Workbench;

class HandEyeDialog : public QDialog {
  Q_OBJECT
 public:
  explicit HandEyeDialog(Workbench* workbench, QWidget* parent = nullptr);

  // The table's pose pairs in metres. Throws Error naming the row and column of
  // a cell that is not a number (quaternions are normalised by the engine).
  std::vector<calib::PosePair> pairs() const;
  void setPairs(const std::vector<calib::PosePair>& pairs);
  calib::HandEyeOptions options() const;
  void setSetup(calib::HandEyeSetup setup);
  void setMethod(calib::HandEyeMethod method);
  BoardImages boardImages() const;
  void setBoardImages(const BoardImages& images);
  // The flange pose of the session's cloud (eye-in-hand), "x,y,z,qw,qx,qy,qz" in m.
  void setSessionFlange(const QString& row);
  // The last computed result.
  const std::optional<calib::HandEyeResult>& result() const { return result_; }

  // What the buttons do (the file buttons ask for the file first). False, with
  // the reason shown in the dialog, on failure.
  bool importCsv(const QString& path);
  bool exportCsv(const QString& path);
  bool saveYaml(const QString& path);
  void compute();
  void findBoards();
  bool applyToSession();
  // The message under the table: what went wrong, or what was done.
  QString note() const;
  bool noteIsError() const { return note_is_error_; }

 signals:
  void computed(bool ok);
  void boardsFound(bool ok);

 private:
  QWidget* makePairsBox();
  QWidget* makeImagesBox();
  QWidget* makeResultBox();
  QLayout* makeButtons();
  void connectJobs();
  void addRow(const calib::PosePair& pair);
  void showResult();
  void showNote(const QString& text, bool error);
  std::optional<Eigen::Isometry3d> sessionFlange() const;  // throws Error for a malformed row
  QString askFile(const QString& title, const QString& filter, bool save);

  Workbench* workbench_;
  QComboBox *setup_ = nullptr, *method_ = nullptr;
  QTableWidget *pairs_ = nullptr, *residuals_ = nullptr;
  QLineEdit *folder_ = nullptr, *flanges_ = nullptr, *board_ = nullptr, *intrinsics_ = nullptr;
  QLineEdit* session_flange_ = nullptr;
  QPlainTextEdit* summary_ = nullptr;
  QLabel* note_ = nullptr;
  QPushButton *compute_ = nullptr, *save_ = nullptr, *apply_ = nullptr;
  std::optional<calib::HandEyeResult> result_;
  QString result_path_;  // the YAML it was saved to
  bool note_is_error_ = false;
};

}  // namespace seamline::app
