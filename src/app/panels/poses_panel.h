#pragma once
// The Poses dock: the torch settings of every seam (the defaults), of the
// selected seam when it has its own (or Own settings to give it some), and the
// names and speeds the RAPID and URScript writers use. The fields are built
// from one table (poses_panel.cpp) as the parameters panel is built from the
// config's. A committed edit (Enter, an arrow, focus leaving a field) asks for
// one undoable change; the panel itself only reflects the session.
#include <QString>
#include <QWidget>

#include <array>

#include "app/weld_settings.h"

class QCheckBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;

namespace seamline::app {

class Session;

class PosesPanel : public QWidget {
  Q_OBJECT
 public:
  enum Field { WorkAngle, TravelAngle, Step, Approach, Retreat, FieldCount };

  explicit PosesPanel(Session* session, QWidget* parent = nullptr);
  QDoubleSpinBox* defaultField(Field f) const { return defaults_[f]; }
  QDoubleSpinBox* seamField(Field f) const { return seam_[f]; }
  QCheckBox* ownSettings() const { return own_; }
  QCheckBox* reverse() const { return reverse_; }
  QLineEdit* toolName() const { return tool_; }
  QLineEdit* workObject() const { return wobj_; }
  QLineEdit* programName() const { return name_; }
  QDoubleSpinBox* weldSpeed() const { return speed_; }  // mm/s
  QDoubleSpinBox* zone() const { return zone_; }        // mm
  QString message() const;                              // why the last edit was refused ("" when it was not)
  // The seam the lower group shows: a line's uid, a path's pathSeamKey; -1: none.
  int shownSeam() const { return uid_; }

 signals:
  // One undo step: the settings after the edit, and its name for the history.
  void changeRequested(const WeldSettings& after, const QString& text);

 private:
  // "line 3", "path C1": the selected seam as the undo texts name it.
  QString seamName() const;
  QGroupBox* buildPoseGroup(const QString& title, std::array<QDoubleSpinBox*, FieldCount>& fields, bool seam);
  QGroupBox* buildProgramGroup();
  void refresh();
  void request(WeldSettings after, const QString& text);
  void defaultEdited(Field f);
  void seamEdited(Field f);
  void ownToggled(bool on);
  void reverseToggled(bool on);
  void programEdited(QWidget* field);

  Session* session_;
  std::array<QDoubleSpinBox*, FieldCount> defaults_{}, seam_{};
  QCheckBox* own_ = nullptr;
  QCheckBox* reverse_ = nullptr;
  QLabel* seamLabel_ = nullptr;
  QLineEdit *name_ = nullptr, *tool_ = nullptr, *wobj_ = nullptr;
  QDoubleSpinBox *speed_ = nullptr, *zone_ = nullptr;
  QLabel* message_ = nullptr;
  int uid_ = -1;
  bool syncing_ = false;
};

}  // namespace seamline::app
