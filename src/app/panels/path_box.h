#pragma once
// The inspector's part for the selected path seams (a curve of a pipe on a
// plate, a colour path): what they are, and trim, reverse, delete, each one
// undo step through PathEdits. Shown only while a path row is selected.
#include <QGroupBox>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace seamline::app {

class Workbench;

class PathBox : public QGroupBox {
  Q_OBJECT
 public:
  PathBox(Workbench* workbench, QWidget* parent = nullptr);
  QPushButton* trimStartButton() const { return trim_start_; }
  QPushButton* trimEndButton() const { return trim_end_; }
  QPushButton* reverseButton() const { return reverse_; }
  QPushButton* deleteButton() const { return delete_; }
  QDoubleSpinBox* trimLength() const { return trim_length_; }

 public slots:
  void refresh();

 private:
  Workbench* workbench_;
  QLabel* summary_;
  QDoubleSpinBox* trim_length_;
  QPushButton *trim_start_, *trim_end_, *reverse_, *delete_;
};

}  // namespace seamline::app
