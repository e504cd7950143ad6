#include "app/panels/lines_panel.h"

#include <QHeaderView>
#include <QItemSelectionModel>

#include <algorithm>

#include "app/panels/lines_model.h"
#include "ui_lines_panel.h"

namespace seamline::app {

LinesPanel::LinesPanel(Session* session, QWidget* parent)
    : QWidget(parent), ui_(std::make_unique<Ui::LinesPanel>()), session_(session) {
  ui_->setupUi(this);
  model_ = new LinesModel(session, this);
  filter_ = new LinesFilter(this);
  filter_->setSourceModel(model_);
  filter_->setSortRole(LinesModel::SortRole);
  ui_->table->setModel(filter_);
  ui_->table->sortByColumn(-1, Qt::AscendingOrder);  // the engine's order: concave first, then by length
  ui_->table->verticalHeader()->hide();
  ui_->table->horizontalHeader()->setStretchLastSection(true);
  ui_->table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  connect(model_, &LinesModel::keepRequested, this, [this](int uid, bool kept) { emit keepRequested({uid}, kept); });
  connect(model_, &LinesModel::pathKeepRequested, this,
          [this](int id, bool kept) { emit pathKeepRequested({id}, kept); });
  connect(ui_->concaveOnly, &QCheckBox::toggled, filter_, &LinesFilter::setConcaveOnly);
  connect(ui_->minLength, QOverload<double>::of(&QDoubleSpinBox::valueChanged), filter_, &LinesFilter::setMinLengthMm);
  connect(ui_->table->selectionModel(), &QItemSelectionModel::selectionChanged, this, &LinesPanel::selectionToSession);
  connect(session_, &Session::selectionChanged, this, &LinesPanel::selectFromSession);
  connect(session_, &Session::pathSelectionChanged, this, &LinesPanel::selectFromSession);
  // A model reset (new lines) drops the view's selection: put the session's back.
  connect(model_, &QAbstractItemModel::modelReset, this, [this] {
    selectFromSession();
    updateSummary();
  });
  connect(filter_, &QAbstractItemModel::layoutChanged, this, &LinesPanel::selectFromSession);
  auto keep = [this](bool kept) {
    const auto uids = selectedUids();
    const auto ids = selectedPathIds();
    // Lines and paths together: one undo step.
    const bool both = !uids.empty() && !ids.empty();
    if (both) session_->undoStack()->beginMacro(kept ? tr("Keep the selection") : tr("Drop the selection"));
    if (!uids.empty()) emit keepRequested(uids, kept);
    if (!ids.empty()) emit pathKeepRequested(ids, kept);
    if (both) session_->undoStack()->endMacro();
  };
  connect(ui_->keepSelected, &QPushButton::clicked, this, [keep] { keep(true); });
  connect(ui_->dropSelected, &QPushButton::clicked, this, [keep] { keep(false); });
  connect(ui_->lookAlong, &QPushButton::clicked, this, &LinesPanel::lookAlongRequested);
  updateSummary();
}

LinesPanel::~LinesPanel() = default;

QTableView* LinesPanel::table() const { return ui_->table; }

std::vector<int> LinesPanel::selectedUids() const {
  std::vector<int> rows;
  for (const QModelIndex& i : ui_->table->selectionModel()->selectedRows())
    if (const int uid = filter_->data(i, LinesModel::UidRole).toInt(); uid >= 0) rows.push_back(uid);
  // The session's order for the lines that stay selected, then the newly selected
  // ones: a Ctrl+click in the table adds at the end, as in the view.
  std::vector<int> uids;
  for (int uid : session_->selection())
    if (std::find(rows.begin(), rows.end(), uid) != rows.end()) uids.push_back(uid);
  for (int uid : rows)
    if (std::find(uids.begin(), uids.end(), uid) == uids.end()) uids.push_back(uid);
  return uids;
}

std::vector<int> LinesPanel::selectedPathIds() const {
  std::vector<int> ids;
  for (const QModelIndex& i : ui_->table->selectionModel()->selectedRows())
    if (const int id = filter_->data(i, LinesModel::PathIdRole).toInt(); id >= 0) ids.push_back(id);
  return ids;
}

void LinesPanel::selectionToSession() {
  if (syncing_) return;
  syncing_ = true;
  session_->setSelection(selectedUids());
  session_->setPathSelection(selectedPathIds());
  syncing_ = false;
}

void LinesPanel::selectFromSession() {
  if (syncing_) return;
  syncing_ = true;
  QItemSelection selection;
  std::vector<int> rows;
  for (int uid : session_->selection()) rows.push_back(model_->rowOf(uid));
  for (int id : session_->pathSelection()) rows.push_back(model_->rowOfPath(id));
  for (int row : rows) {
    if (row < 0) continue;
    const QModelIndex i = filter_->mapFromSource(model_->index(row, 0));
    if (i.isValid()) selection.select(i, i.siblingAtColumn(LinesModel::ColumnCount - 1));
  }
  ui_->table->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  if (!selection.isEmpty()) ui_->table->scrollTo(selection.indexes().front());
  syncing_ = false;
}

void LinesPanel::updateSummary() {
  int kept = 0, concave = 0;
  for (const auto& l : session_->lines().lines()) {
    kept += l.kept;
    concave += l.concave;
  }
  int paths = 0, keptPaths = 0;
  for (const auto& p : session_->paths()) {
    ++paths;
    keptPaths += p.kept;
  }
  QString text = tr("%1 lines, %2 concave, %3 kept").arg(session_->lines().size()).arg(concave).arg(kept);
  if (paths > 0)
    text += paths == 1 ? tr("; 1 path, %1 kept").arg(keptPaths) : tr("; %1 paths, %2 kept").arg(paths).arg(keptPaths);
  ui_->summary->setText(text);
}

}  // namespace seamline::app
