#pragma once
// The lines table dock: sortable, filtered, its selection in step with the
// session's (and so with the 3D view) both ways.
#include <QWidget>

#include <memory>
#include <vector>

#include "app/session.h"

namespace Ui {
class LinesPanel;
}
class QTableView;

namespace seamline::app {

class LinesModel;
class LinesFilter;

class LinesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit LinesPanel(Session* session, QWidget* parent = nullptr);
  ~LinesPanel() override;
  QTableView* table() const;
  LinesModel* model() const { return model_; }
  LinesFilter* filter() const { return filter_; }

 signals:
  void keepRequested(const std::vector<int>& uids, bool kept);
  void pathKeepRequested(const std::vector<int>& ids, bool kept);
  void lookAlongRequested();

 private:
  void selectFromSession();
  void selectionToSession();
  std::vector<int> selectedUids() const;
  std::vector<int> selectedPathIds() const;
  void updateSummary();

  std::unique_ptr<Ui::LinesPanel> ui_;
  Session* session_;
  LinesModel* model_;
  LinesFilter* filter_;
  bool syncing_ = false;
};

}  // namespace seamline::app
