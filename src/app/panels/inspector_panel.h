#pragma once
// The selected line in numbers (endpoints and length in mm, direction in
// degrees), and every line tool by typed values: move, rotate, length, delete,
// split, merge, trim, snap, add. Each change is one undoable edit. The tools
// that take the selection as it is (split, merge, trim to, trim both, trim to
// plane, snap ends) are actions with keys: the window lists them in its Edit
// menu, and the panel's buttons trigger the same actions.
#include <QList>
#include <QWidget>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <optional>

namespace Ui {
class InspectorPanel;
}
class QAbstractButton;
class QAction;

namespace seamline::app {

class Session;
class Workbench;

class InspectorPanel : public QWidget {
  Q_OBJECT
 public:
  InspectorPanel(Workbench* workbench, QWidget* parent = nullptr);
  ~InspectorPanel() override;
  Ui::InspectorPanel* ui() { return ui_.get(); }
  // Split, Merge, Trim to, Trim both, Trim to plane, Snap ends (object names
  // actionSplit, ...), enabled when the selection allows them.
  const QList<QAction*>& toolActions() const { return tool_actions_; }

 public slots:
  // The last point clicked in the view: a pivot for rotations, a place to split.
  void setPickedPoint(const Eigen::Vector3d& point);
  void refresh();

 signals:
  void addLineRequested();

 private:
  void connectTools();
  void createToolActions();
  QAction* toolAction(QAbstractButton* button, const char* name, const QString& text, const char* keys,
                      const std::function<void()>& run);
  int current() const;  // the first selected line, or -1
  std::vector<int> selected() const;
  void editEndpoint();
  void editLength();

  std::unique_ptr<Ui::InspectorPanel> ui_;
  Workbench* workbench_;
  Session* session_;
  std::optional<Eigen::Vector3d> picked_;
  bool refreshing_ = false;
  QList<QAction*> tool_actions_;
};

}  // namespace seamline::app
