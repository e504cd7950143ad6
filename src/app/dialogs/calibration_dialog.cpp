#include "app/dialogs/calibration_dialog.h"

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QHeaderView>
#include <QStyledItemDelegate>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "app/qt_text.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "core/errors.h"
#include "edges/edge_types.h"
#include "edit/feature_snap.h"
#include "ui_calibration_dialog.h"

namespace seamline::app {

namespace {
// How far a picked sensor point may be from a corner or line end to snap to it,
// and how close on the screen a click must be to a corner or end to take it
// (what the operator aims at: the sphere, whatever surface lies in front of it).
constexpr double kSnapDistance = 0.015;  // m
constexpr int kSnapPixels = 10;

// Millimetres, typed: a spin box without the default one's 0-99.99 range.
class MillimetreDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const override {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(-1e7, 1e7);
    box->setDecimals(3);
    box->setSuffix(" mm");
    box->setFrame(false);
    return box;
  }
};

// A pair's weight: 0 leaves it out of the fit.
class WeightDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const override {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(0, 1e6);
    box->setDecimals(3);
    box->setFrame(false);
    return box;
  }
};

constexpr int kWeightColumn = 6;

// The control points a calibration file lists, with their weights.
std::vector<calib::PointPair> pairsOf(const calib::CalibrationFile& c) {
  std::vector<calib::PointPair> p;
  for (const auto& r : c.pairs) p.push_back({r.sensor, r.robot, r.weight});
  return p;
}

int usedPairs(const calib::CalibrationFile& c) {
  return static_cast<int>(std::count_if(c.pairs.begin(), c.pairs.end(), [](const auto& p) { return p.used(); }));
}

QString mm(double metres, int decimals = 3) { return QString::number(metres * 1000, 'f', decimals); }
}  // namespace

CalibrationDialog::CalibrationDialog(Workbench* workbench, SceneView* view, QWidget* parent)
    : QDialog(parent), ui_(std::make_unique<Ui::CalibrationDialog>()), workbench_(workbench), view_(view) {
  ui_->setupUi(this);
  setUpTables();
  connectPairs();
  connectFiles();
  connect(ui_->compute, &QPushButton::clicked, this, &CalibrationDialog::compute);
  connect(ui_->apply, &QPushButton::clicked, this, &CalibrationDialog::applyToSession);
  connect(ui_->close, &QPushButton::clicked, this, &QDialog::close);
  connectJobs();
  if (const auto& c = workbench_->session()->calibration()) {
    result_ = *c;
    result_path_ = workbench_->session()->calibrationPath();
    setPairs(pairsOf(*c));
    showResult();
  }
}

// The pairs table (mm and weight editors) and the residuals' columns.
void CalibrationDialog::setUpTables() {
  setModal(false);
  ui_->pairs->setItemDelegate(new MillimetreDelegate(ui_->pairs));
  ui_->pairs->setItemDelegateForColumn(kWeightColumn, new WeightDelegate(ui_->pairs));
  ui_->pairs->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  ui_->pairs->setSelectionBehavior(QAbstractItemView::SelectRows);
  ui_->transform->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  const QStringList residualColumns = {
      tr("transformed x"), tr("y"),   tr("z mm"), tr("error x"), tr("y"),         tr("z mm"),
      tr("|error| mm"),    tr("% x"), tr("% y"),  tr("% z"),     tr("% of span"), tr("leave-one-out mm"),
      tr("flag")};
  ui_->residuals->setColumnCount(residualColumns.size());
  ui_->residuals->setHorizontalHeaderLabels(residualColumns);
  ui_->residuals->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  ui_->saveYaml->setEnabled(false);
  ui_->apply->setEnabled(false);
}

// Adding, removing and picking pairs.
void CalibrationDialog::connectPairs() {
  connect(ui_->addRow, &QPushButton::clicked, this, [this] {
    addRow(calib::PointPair{});
    ui_->pairs->selectRow(ui_->pairs->rowCount() - 1);
  });
  connect(ui_->removeRow, &QPushButton::clicked, this, [this] {
    const auto rows = ui_->pairs->selectionModel()->selectedRows();
    for (int i = rows.size() - 1; i >= 0; --i) ui_->pairs->removeRow(rows[i].row());
  });
  connect(ui_->pickSensor, &QPushButton::toggled, this, [this](bool on) {
    if (!on) {
      if (view_->pickPurpose() == PickPurpose::SensorPoint) view_->cancelMode();
      return;
    }
    if (!workbench_->session()->hasCloud()) {
      QSignalBlocker block(ui_->pickSensor);
      ui_->pickSensor->setChecked(false);
      showNote(tr("Open a cloud first: the sensor points are picked in it."), true);
      return;
    }
    if (ui_->pairs->currentRow() < 0) {
      addRow(calib::PointPair{});
      ui_->pairs->selectRow(ui_->pairs->rowCount() - 1);
    }
    view_->startPick(PickPurpose::SensorPoint, tr("Calibration: click the control point in the cloud"));
    showNote(tr("Click the control point in the 3D view (Esc cancels)."), false);
  });
  connect(view_, &SceneView::toolPointPicked, this,
          [this](PickPurpose purpose, qint64 index, const Eigen::Vector3d& p, const QPoint& pixel) {
            if (purpose == PickPurpose::SensorPoint) picked(index, p, pixel);
          });
  connect(view_, &SceneView::statusMessage, this, [this](const QString&) {
    if (view_->pickPurpose() != PickPurpose::SensorPoint) {
      QSignalBlocker block(ui_->pickSensor);
      ui_->pickSensor->setChecked(false);
    }
  });
}

// Import and export of the pairs (CSV) and the calibration (YAML).
void CalibrationDialog::connectFiles() {
  connect(ui_->importCsv, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Import control points"), QString(),
                                                   tr("Pairs CSV (*.csv *.txt);;All files (*)"));
    if (!f.isEmpty()) importCsv(f);
  });
  connect(ui_->exportCsv, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Export control points"), "pairs.csv",
                                                   tr("Pairs CSV (*.csv);;All files (*)"));
    if (!f.isEmpty()) exportCsv(f);
  });
  connect(ui_->loadYaml, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Load calibration"), QString(),
                                                   tr("Calibration (*.yaml *.yml);;All files (*)"));
    if (!f.isEmpty()) loadYaml(f);
  });
  connect(ui_->saveYaml, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Save calibration"), "calibration.yaml",
                                                   tr("Calibration (*.yaml *.yml);;All files (*)"));
    if (!f.isEmpty()) saveYaml(f);
  });
}

// A computation's outcome, from the calibration job.
void CalibrationDialog::connectJobs() {
  connect(workbench_->calibration(), &CalibrationJobs::computed, this, [this](bool ok, const QString& why) {
    ui_->compute->setEnabled(true);
    if (!ok) {
      showNote(tr("Not computed: %1").arg(why), true);
      emit computed(false);
      return;
    }
    result_ = workbench_->calibration()->lastComputed();
    result_path_.clear();
    showResult();
    const int used = usedPairs(*result_);
    const int out = static_cast<int>(result_->pairs.size()) - used;
    showNote(out ? tr("Computed from %1 pairs (%2 left out: weight 0).").arg(used).arg(out)
                 : tr("Computed from %1 pairs.").arg(used),
             false);
    emit computed(true);
  });
}

CalibrationDialog::~CalibrationDialog() {
  if (view_->pickPurpose() == PickPurpose::SensorPoint) view_->cancelMode();
}

void CalibrationDialog::addRow(const calib::PointPair& pair) {
  const int row = ui_->pairs->rowCount();
  ui_->pairs->insertRow(row);
  for (int c = 0; c < 6; ++c) {
    const double v = c < 3 ? pair.sensor[c] : pair.robot[c - 3];
    auto* item = new QTableWidgetItem;
    item->setData(Qt::EditRole, std::round(v * 1e6) / 1e3);  // mm, to the micrometre
    ui_->pairs->setItem(row, c, item);
  }
  auto* weight = new QTableWidgetItem;
  weight->setData(Qt::EditRole, pair.weight);
  ui_->pairs->setItem(row, kWeightColumn, weight);
}

std::vector<calib::PointPair> CalibrationDialog::pairs() const {
  std::vector<calib::PointPair> out;
  for (int r = 0; r < ui_->pairs->rowCount(); ++r) {
    calib::PointPair p;
    for (int c = 0; c < 6; ++c) {
      const QTableWidgetItem* item = ui_->pairs->item(r, c);
      bool ok = false;
      const double v = item ? item->data(Qt::EditRole).toDouble(&ok) : 0.0;
      if (!ok || !std::isfinite(v))
        throw Error("pair " + std::to_string(r + 1) + ", " + ui_->pairs->horizontalHeaderItem(c)->text().toStdString() +
                    ": not a number");
      (c < 3 ? p.sensor[c] : p.robot[c - 3]) = v / 1000.0;
    }
    // A row without a weight cell (none typed yet) weighs 1, as a CSV row without the column.
    if (const QTableWidgetItem* item = ui_->pairs->item(r, kWeightColumn)) {
      bool ok = false;
      p.weight = item->data(Qt::EditRole).toDouble(&ok);
      if (!ok || !std::isfinite(p.weight) || p.weight < 0)
        throw Error("pair " + std::to_string(r + 1) + ", weight: not a number of 0 or more");
    }
    out.push_back(p);
  }
  return out;
}

void CalibrationDialog::setPairs(const std::vector<calib::PointPair>& pairs) {
  ui_->pairs->setRowCount(0);
  for (const auto& p : pairs) addRow(p);
}

void CalibrationDialog::showNote(const QString& text, bool error) {
  ui_->pickNote->setText(text);
  ui_->pickNote->setStyleSheet(error ? "color: #c0392b;" : "");
}

QString CalibrationDialog::note() const { return ui_->pickNote->text(); }

bool CalibrationDialog::importCsv(const QString& path) {
  try {
    setPairs(calib::readPairsCsv(path.toStdString()));
  } catch (const Error& e) {
    showNote(tr("Import failed: %1").arg(qs(e.what())), true);
    return false;
  }
  showNote(tr("Imported %1 pairs from %2.").arg(ui_->pairs->rowCount()).arg(QFileInfo(path).fileName()), false);
  return true;
}

bool CalibrationDialog::exportCsv(const QString& path) {
  try {
    calib::writePairsCsv(pairs(), path.toStdString());
  } catch (const Error& e) {
    showNote(tr("Export failed: %1").arg(qs(e.what())), true);
    return false;
  }
  showNote(tr("Exported %1 pairs to %2.").arg(ui_->pairs->rowCount()).arg(QFileInfo(path).fileName()), false);
  return true;
}

bool CalibrationDialog::loadYaml(const QString& path) {
  try {
    result_ = calib::readCalibrationFile(path.toStdString());
  } catch (const Error& e) {
    showNote(tr("Load failed: %1").arg(qs(e.what())), true);
    return false;
  }
  result_path_ = path;
  if (!result_->pairs.empty()) setPairs(pairsOf(*result_));
  showResult();
  showNote(tr("Loaded %1.").arg(QFileInfo(path).fileName()), false);
  return true;
}

bool CalibrationDialog::saveYaml(const QString& path) {
  if (!result_) return false;
  try {
    calib::writeCalibrationFile(*result_, path.toStdString());
  } catch (const Error& e) {
    showNote(tr("Save failed: %1").arg(qs(e.what())), true);
    return false;
  }
  result_path_ = path;
  showNote(tr("Saved %1.").arg(QFileInfo(path).fileName()), false);
  return true;
}

void CalibrationDialog::compute() {
  std::vector<calib::PointPair> p;
  try {
    p = pairs();
  } catch (const Error& e) {
    showNote(qs(e.what()), true);
    emit computed(false);
    return;
  }
  calib::CalibrationOptions options;
  options.estimate_scale = ui_->estimateScale->isChecked();
  ui_->compute->setEnabled(false);
  showNote(tr("Computing..."), false);
  workbench_->calibration()->compute(p, options);
}

void CalibrationDialog::applyToSession() {
  if (!result_) return;
  workbench_->calibration()->apply(*result_, result_path_);
  showNote(tr("Applied: exports and the robot axes in the view use this calibration."), false);
}

void CalibrationDialog::picked(qint64 index, const Eigen::Vector3d& point, const QPoint& pixel) {
  QSignalBlocker block(ui_->pickSensor);
  ui_->pickSensor->setChecked(false);
  std::vector<Eigen::Vector3d> corners;
  if (const auto result = workbench_->session()->result())
    for (const auto& c : result->corners) corners.push_back(c.point);
  const auto targets = edit::snapTargets(corners, workbench_->session()->lines());
  // On the screen first: the corner or end the click aims at.
  std::optional<edit::SnapTarget> snap;
  int best = kSnapPixels + 1;
  for (const auto& t : targets) {
    const QPoint s = view_->screenPosition(t.point);
    if (s.x() < 0) continue;
    const int d = (s - pixel).manhattanLength();
    if (d < best) best = d, snap = t;  // strictly nearer: corners (listed first) win a tie
  }
  // Then in space, around the cloud point under the click.
  if (!snap && index >= 0) snap = edit::nearestTarget(point, targets, kSnapDistance);
  if (!snap && index < 0) {
    showNote(tr("No point there: click on the cloud, a corner or a line end."), true);
    return;
  }
  int row = ui_->pairs->currentRow();
  if (row < 0) {
    addRow(calib::PointPair{});
    row = ui_->pairs->rowCount() - 1;
  }
  const Eigen::Vector3d p = snap ? snap->point : point;
  for (int c = 0; c < 3; ++c) ui_->pairs->item(row, c)->setData(Qt::EditRole, std::round(p[c] * 1e6) / 1e3);
  ui_->pairs->selectRow(row);
  if (snap)
    showNote(tr("Pair %1: snapped to %2.").arg(row + 1).arg(qs(snap->what)), false);
  else
    showNote(
        tr("Pair %1: the picked point (no corner or line end within %2 mm).").arg(row + 1).arg(kSnapDistance * 1000),
        false);
}

void CalibrationDialog::showResult() {
  ui_->saveYaml->setEnabled(result_.has_value());
  ui_->apply->setEnabled(result_.has_value());
  ui_->residuals->setRowCount(0);
  if (!result_) {
    ui_->transform->setText(tr("Not computed yet."));
    return;
  }
  const SimilarityTransform& t = result_->transform;
  const Eigen::Quaterniond q(t.rotation);
  const Eigen::AngleAxisd aa(t.rotation);
  QString text;
  for (int r = 0; r < 3; ++r)
    text += QString("%1 [%2 %3 %4]\n")
                .arg(r == 1 ? "R =" : "   ")
                .arg(t.rotation(r, 0), 10, 'f', 6)
                .arg(t.rotation(r, 1), 10, 'f', 6)
                .arg(t.rotation(r, 2), 10, 'f', 6);
  text += tr("quaternion w x y z: %1 %2 %3 %4\n")
              .arg(q.w(), 0, 'f', 6)
              .arg(q.x(), 0, 'f', 6)
              .arg(q.y(), 0, 'f', 6)
              .arg(q.z(), 0, 'f', 6);
  text += tr("axis-angle: axis (%1, %2, %3), %4 deg\n")
              .arg(aa.axis().x(), 0, 'f', 4)
              .arg(aa.axis().y(), 0, 'f', 4)
              .arg(aa.axis().z(), 0, 'f', 4)
              .arg(aa.angle() * 180 / M_PI, 0, 'f', 3);
  text += tr("T = (%1, %2, %3) mm   scale %4\n")
              .arg(mm(t.translation.x()))
              .arg(mm(t.translation.y()))
              .arg(mm(t.translation.z()))
              .arg(t.scale, 0, 'g', 9);
  const int used = usedPairs(*result_);
  text += tr("RMS %1 mm over %2 pairs%3; span of the robot points %4 mm")
              .arg(mm(result_->rms))
              .arg(used)
              .arg(used < int(result_->pairs.size()) ? tr(" (%1 left out)").arg(int(result_->pairs.size()) - used)
                                                     : QString())
              .arg(mm(result_->span, 1));
  if (!result_path_.isEmpty()) text += tr("\nfile: %1").arg(result_path_);
  ui_->transform->setText(text);
  for (const auto& p : result_->pairs) {
    const int row = ui_->residuals->rowCount();
    ui_->residuals->insertRow(row);
    const Eigen::Vector3d e = p.transformed - p.robot;
    const QStringList cells = {mm(p.transformed.x()),
                               mm(p.transformed.y()),
                               mm(p.transformed.z()),
                               mm(e.x()),
                               mm(e.y()),
                               mm(e.z()),
                               mm(p.error),
                               QString::number(p.percent_error.x(), 'f', 3),
                               QString::number(p.percent_error.y(), 'f', 3),
                               QString::number(p.percent_error.z(), 'f', 3),
                               QString::number(p.percent_of_span, 'f', 3),
                               std::isfinite(p.leave_one_out_error) ? mm(p.leave_one_out_error) : QString("-"),
                               p.suspicious ? tr("check this pair")
                               : p.used()   ? QString()
                                            : tr("left out (weight 0)")};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (p.suspicious) item->setBackground(QColor(250, 205, 195));
      if (!p.used()) item->setForeground(QColor(128, 128, 128));
      ui_->residuals->setItem(row, c, item);
    }
  }
  QStringList warnings;
  for (const auto& w : result_->warnings) warnings << qs(w);
  ui_->warnings->setText(warnings.isEmpty() ? QString() : tr("Warnings: %1").arg(warnings.join("; ")));
  ui_->warnings->setStyleSheet(warnings.isEmpty() ? "" : "color: #b9770e;");
}

}  // namespace seamline::app
