#pragma once
// The Poses dock's torch box: Check clearance, what the check found for the
// seam shown (the nearest approach, the poses flagged, the suggested angles
// with Apply suggestion), and a slider that moves the torch along that seam in
// the 3D view. It shows what the Poses tool gives it and asks through signals.
#include <QGroupBox>
#include <QString>

class QLabel;
class QPushButton;
class QSlider;

namespace seamline::app {

struct SeamTorch;

class TorchBox : public QGroupBox {
  Q_OBJECT
 public:
  explicit TorchBox(QWidget* parent = nullptr);
  QPushButton* checkButton() const { return check_; }
  QPushButton* applyButton() const { return apply_; }
  QSlider* slider() const { return slider_; }
  QString summary() const;
  QString poseText() const;

  // The seam shown (null: none, with `none_reason`), the clearance checked
  // against (m), and the line's label. The slider keeps its pose while the
  // seam keeps its number of poses.
  void showSeam(const SeamTorch* seam, double clearance, const QString& label, const QString& none_reason);
  // The pose the slider is at, described (position, in the frame the program is written in).
  void setPoseText(const QString& text);
  int pose() const;
  void setChecking(bool running);

 signals:
  void checkRequested();
  void applyRequested();
  void poseChosen(int index);

 private:
  QPushButton *check_ = nullptr, *apply_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel *summary_ = nullptr, *pose_ = nullptr;
};

// "nearest 0.2 mm; 23 of 27 poses nearer than 5.0 mm" and the like, for the box and the lines table.
QString clearanceSummary(const SeamTorch& seam, double clearance);
// "Clears at work -10.0 deg, travel 0.0 deg (nearest 6.1 mm)", or why not; empty when nothing is flagged.
QString suggestionText(const SeamTorch& seam);

}  // namespace seamline::app
