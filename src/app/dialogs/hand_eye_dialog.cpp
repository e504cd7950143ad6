#include "app/dialogs/hand_eye_dialog.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <Eigen/Geometry>

#include <cmath>
#include <iomanip>
#include <sstream>

#include "app/jobs/job_gate.h"
#include "app/qt_text.h"
#include "app/workbench.h"
#include "calib/hand_eye_io.h"
#include "calib/pose_math.h"
#include "core/atomic_file.h"
#include "core/errors.h"

namespace seamline::app {

namespace {

// The table's columns: the flange in the base, then the target in the camera;
// translations in mm (the operator's unit), quaternions w x y z.
const QStringList& pairColumns() {
  static const QStringList c = {QObject::tr("flange x mm"), QObject::tr("y mm"),        QObject::tr("z mm"),
                                QObject::tr("qw"),          QObject::tr("qx"),          QObject::tr("qy"),
                                QObject::tr("qz"),          QObject::tr("target x mm"), QObject::tr("y mm"),
                                QObject::tr("z mm"),        QObject::tr("qw"),          QObject::tr("qx"),
                                QObject::tr("qy"),          QObject::tr("qz")};
  return c;
}

bool isTranslation(int column) { return column % 7 < 3; }

// A pose as seven cells: mm to a nanometre, the quaternion (w >= 0) to 1e-9.
void poseCells(const Eigen::Isometry3d& pose, double* out) {
  Eigen::Quaterniond q(pose.linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d t = pose.translation() * 1000;
  const double v[7] = {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()};
  std::copy(v, v + 7, out);
}

// The transform three ways and how it was found; the per-pose residuals are
// in the table beside it.
QString summaryText(const calib::HandEyeResult& r) {
  const bool inHand = r.setup == calib::HandEyeSetup::EyeInHand;
  const Eigen::Matrix3d& R = r.hand_eye.linear();
  Eigen::Quaterniond q(R);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::AngleAxisd aa(R);
  const Eigen::Vector3d t = r.hand_eye.translation() * 1000;
  QString s = inHand ? QObject::tr("The camera in the flange (flange = X * camera):\n")
                     : QObject::tr("The camera in the robot base (base = X * camera):\n");
  for (int i = 0; i < 3; ++i)
    s += QString::asprintf("  [%9.6f %9.6f %9.6f]  %10.3f mm\n", R(i, 0), R(i, 1), R(i, 2), t(i));
  s += QObject::tr("quaternion w x y z  %1 %2 %3 %4\n")
           .arg(q.w(), 0, 'f', 6)
           .arg(q.x(), 0, 'f', 6)
           .arg(q.y(), 0, 'f', 6)
           .arg(q.z(), 0, 'f', 6);
  s += QObject::tr("axis-angle  %1 deg about (%2 %3 %4)\n")
           .arg(aa.angle() * 180 / M_PI, 0, 'f', 4)
           .arg(aa.axis().x(), 0, 'f', 4)
           .arg(aa.axis().y(), 0, 'f', 4)
           .arg(aa.axis().z(), 0, 'f', 4);
  s += QObject::tr("rms %1 deg, %2 mm over %3 poses; %4")
           .arg(r.rms_rotation_deg, 0, 'f', 4)
           .arg(r.rms_translation * 1000, 0, 'f', 3)
           .arg(r.poses.size())
           .arg(QString::fromStdString(calib::methodName(r.method)));
  if (!r.start.empty())
    s += QObject::tr(" from %1, %2 iterations").arg(QString::fromStdString(r.start)).arg(r.iterations);
  s += QObject::tr("\nmotions: the largest rotation %1 deg, about a second axis %2 deg\nclosed forms (rms deg, mm):\n")
           .arg(r.largest_rotation_deg, 0, 'f', 1)
           .arg(r.second_axis_rotation_deg, 0, 'f', 1);
  for (const auto& c : r.closed_forms)
    s += c.failed ? QObject::tr("  %1 failed\n").arg(QString::fromStdString(c.method))
                  : QString("  %1 %2, %3\n")
                        .arg(QString::fromStdString(c.method), -10)
                        .arg(c.rms_rotation_deg, 0, 'f', 4)
                        .arg(c.rms_translation * 1000, 0, 'f', 3);
  return s;
}

QString cellText(double v, int column) { return QString::number(v, 'f', isTranslation(column) ? 6 : 9); }
}  // namespace

HandEyeDialog::HandEyeDialog(Workbench* workbench, QWidget* parent) : QDialog(parent), workbench_(workbench) {
  setObjectName("handEyeDialog");
  setWindowTitle(tr("Hand-eye calibration"));
  setModal(false);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(makePairsBox());
  split->addWidget(makeImagesBox());
  split->addWidget(makeResultBox());
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 0);
  split->setStretchFactor(2, 2);
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  setup_ = new QComboBox(this);
  setup_->setObjectName("setup");
  setup_->addItem(tr("Eye in hand: the camera on the flange"), int(calib::HandEyeSetup::EyeInHand));
  setup_->addItem(tr("Eye to hand: a fixed camera, the target on the flange"), int(calib::HandEyeSetup::EyeToHand));
  method_ = new QComboBox(this);
  method_->setObjectName("method");
  for (const auto& m : calib::methodNames()) method_->addItem(qs(m), qs(m));
  method_->setCurrentIndex(method_->findData("refined"));
  method_->setToolTip(tr("refined: the best closed form, then every pose's residual minimised together"));
  form->addRow(tr("Setup"), setup_);
  form->addRow(tr("Method"), method_);
  layout->addLayout(form);
  layout->addWidget(split, 1);
  note_ = new QLabel(this);
  note_->setObjectName("note");
  note_->setWordWrap(true);
  layout->addWidget(note_);
  layout->addLayout(makeButtons());
  connectJobs();
  resize(1100, 760);
}

QWidget* HandEyeDialog::makePairsBox() {
  auto* box = new QGroupBox(tr("Pose pairs: the flange in the robot base, the target in the camera"), this);
  auto* v = new QVBoxLayout(box);
  pairs_ = new QTableWidget(0, pairColumns().size(), box);
  pairs_->setObjectName("pairs");
  pairs_->setHorizontalHeaderLabels(pairColumns());
  pairs_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  pairs_->setSelectionBehavior(QAbstractItemView::SelectRows);
  v->addWidget(pairs_);
  auto* row = new QHBoxLayout;
  const std::pair<const char*, QString> buttons[] = {{"addRow", tr("Add row")},
                                                     {"removeRows", tr("Remove rows")},
                                                     {"importCsv", tr("Import CSV...")},
                                                     {"exportCsv", tr("Export CSV...")}};
  for (const auto& [name, text] : buttons) {
    auto* b = new QPushButton(text, box);
    b->setObjectName(name);
    row->addWidget(b);
  }
  row->addStretch(1);
  v->addLayout(row);
  connect(box->findChild<QPushButton*>("addRow"), &QPushButton::clicked, this, [this] {
    addRow(calib::PosePair{});
    pairs_->selectRow(pairs_->rowCount() - 1);
  });
  connect(box->findChild<QPushButton*>("removeRows"), &QPushButton::clicked, this, [this] {
    const auto rows = pairs_->selectionModel()->selectedRows();
    for (int i = rows.size() - 1; i >= 0; --i) pairs_->removeRow(rows[i].row());
  });
  connect(box->findChild<QPushButton*>("importCsv"), &QPushButton::clicked, this, [this] {
    const QString f = askFile(tr("Import pose pairs"), tr("Pose pairs (*.csv);;All files (*)"), false);
    if (!f.isEmpty()) importCsv(f);
  });
  connect(box->findChild<QPushButton*>("exportCsv"), &QPushButton::clicked, this, [this] {
    const QString f = askFile(tr("Export pose pairs"), tr("Pose pairs (*.csv)"), true);
    if (!f.isEmpty()) exportCsv(f);
  });
  return box;
}

QWidget* HandEyeDialog::makeImagesBox() {
  auto* box = new QGroupBox(tr("Or from chessboard images, one per flange pose"), this);
  auto* form = new QFormLayout(box);
  auto field = [this, box, form](QLineEdit*& edit, const char* name, const QString& label, const QString& tip,
                                 int browse) {
    edit = new QLineEdit(box);
    edit->setObjectName(name);
    edit->setPlaceholderText(tip);
    auto* row = new QHBoxLayout;
    row->addWidget(edit, 1);
    if (browse >= 0) {
      auto* b = new QPushButton(tr("Browse..."), box);
      row->addWidget(b);
      connect(b, &QPushButton::clicked, this, [this, edit, browse] {
        const QString f = browse == 0 ? QFileDialog::getExistingDirectory(this, tr("Chessboard images"))
                                      : askFile(tr("Open"),
                                                browse == 1 ? tr("CSV (*.csv);;All files (*)")
                                                            : tr("YAML (*.yaml *.yml);;All files (*)"),
                                                false);
        if (!f.isEmpty()) edit->setText(f);
      });
    }
    form->addRow(label, row);
  };
  field(folder_, "imagesFolder", tr("Images"), tr("a folder of images, or a recording (its rgb/)"), 0);
  field(flanges_, "flangePoses", tr("Flange poses"), tr("CSV fx,fy,fz,fqw,fqx,fqy,fqz in m, the images' order"), 1);
  field(board_, "board", tr("Board"), tr("inner corners and square: WxH:SQUARE_M"), -1);
  board_->setText("9x6:0.025");
  field(intrinsics_, "intrinsics", tr("Intrinsics"),
        tr("the colour camera's YAML; empty: the folder's intrinsics.yaml"), 2);
  auto* find = new QPushButton(tr("Find boards"), box);
  find->setObjectName("findBoards");
  connect(find, &QPushButton::clicked, this, &HandEyeDialog::findBoards);
  form->addRow(QString(), find);
  return box;
}

QWidget* HandEyeDialog::makeResultBox() {
  auto* box = new QGroupBox(tr("Result"), this);
  auto* v = new QHBoxLayout(box);
  summary_ = new QPlainTextEdit(box);
  summary_->setObjectName("summary");
  summary_->setReadOnly(true);
  summary_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  summary_->setLineWrapMode(QPlainTextEdit::NoWrap);
  summary_->setPlaceholderText(tr("Compute: the transform, the residuals and the closed forms' scores"));
  residuals_ = new QTableWidget(0, 5, box);
  residuals_->setObjectName("residuals");
  residuals_->setHorizontalHeaderLabels({tr("deg"), tr("mm"), tr("left out: deg"), tr("mm"), tr("flag")});
  residuals_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  residuals_->horizontalHeader()->setStretchLastSection(true);
  residuals_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  residuals_->setToolTip(
      tr("Per pose: the measured target pose against the predicted one, and the same with the pose left out of "
         "the solution (the honest error)"));
  v->addWidget(summary_, 1);
  v->addWidget(residuals_, 1);
  return box;
}

QLayout* HandEyeDialog::makeButtons() {
  auto* row = new QHBoxLayout;
  session_flange_ = new QLineEdit(this);
  session_flange_->setObjectName("sessionFlange");
  session_flange_->setPlaceholderText(tr("eye in hand: the flange pose of the session's cloud, x,y,z,qw,qx,qy,qz (m)"));
  row->addWidget(session_flange_, 1);
  compute_ = new QPushButton(tr("Compute"), this);
  compute_->setObjectName("compute");
  save_ = new QPushButton(tr("Save YAML..."), this);
  save_->setObjectName("saveYaml");
  apply_ = new QPushButton(tr("Apply to session"), this);
  apply_->setObjectName("apply");
  auto* close = new QPushButton(tr("Close"), this);
  close->setObjectName("close");
  for (auto* b : {compute_, save_, apply_, close}) row->addWidget(b);
  save_->setEnabled(false);
  apply_->setEnabled(false);
  connect(compute_, &QPushButton::clicked, this, &HandEyeDialog::compute);
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString f = askFile(tr("Save the hand-eye calibration"), tr("Calibration (*.yaml *.yml)"), true);
    if (!f.isEmpty()) saveYaml(f);
  });
  connect(apply_, &QPushButton::clicked, this, &HandEyeDialog::applyToSession);
  connect(close, &QPushButton::clicked, this, &QDialog::close);
  return row;
}

void HandEyeDialog::connectJobs() {
  HandEyeJobs* jobs = workbench_->handEye();
  connect(jobs, &HandEyeJobs::computed, this, [this, jobs](bool ok, const QString& why) {
    compute_->setEnabled(true);
    if (!ok) {
      showNote(tr("Not computed: %1").arg(why), true);
      emit computed(false);
      return;
    }
    result_ = jobs->lastResult();
    result_path_.clear();
    showResult();
    emit computed(true);
  });
  connect(jobs, &HandEyeJobs::boardsFound, this, [this, jobs](bool ok, const QString& why) {
    if (!ok) {
      showNote(tr("No pose pairs from the images: %1").arg(why), true);
      emit boardsFound(false);
      return;
    }
    setPairs(jobs->lastPairs());
    QStringList missed;
    for (const auto& v : jobs->lastViews())
      if (!v.found) missed << tr("%1 (%2)").arg(QFileInfo(qs(v.image)).fileName(), qs(v.reason));
    QString text = tr("%1 pose pairs from %2 images.").arg(jobs->lastPairs().size()).arg(jobs->lastViews().size());
    if (!missed.isEmpty()) text += tr(" Left out: %1.").arg(missed.join(", "));
    showNote(text, false);
    emit boardsFound(true);
  });
}

std::vector<calib::PosePair> HandEyeDialog::pairs() const {
  std::ostringstream csv;
  for (int r = 0; r < pairs_->rowCount(); ++r) {
    for (int c = 0; c < pairs_->columnCount(); ++c) {
      const QTableWidgetItem* item = pairs_->item(r, c);
      bool ok = false;
      const double v = item ? item->text().trimmed().toDouble(&ok) : 0;
      if (!ok || !std::isfinite(v))
        throw Error(tr("Row %1, column %2: '%3' is not a number")
                        .arg(r + 1)
                        .arg(pairColumns()[c], item ? item->text() : QString())
                        .toStdString());
      csv << (c ? "," : "") << std::setprecision(17) << (isTranslation(c) ? v / 1000 : v);
    }
    csv << '\n';
  }
  try {
    return calib::parsePosePairsCsv(csv.str(), "the pose table");
  } catch (const Error& e) {
    // The text's line is the table's row.
    throw Error(
        QString::fromUtf8(e.what()).replace(QRegularExpression("^'the pose table' line "), "Row ").toStdString());
  }
}

void HandEyeDialog::setPairs(const std::vector<calib::PosePair>& pairs) {
  pairs_->setRowCount(0);
  for (const auto& p : pairs) addRow(p);
}

void HandEyeDialog::addRow(const calib::PosePair& pair) {
  double v[14];
  poseCells(pair.flange, v);
  poseCells(pair.target, v + 7);
  const int r = pairs_->rowCount();
  pairs_->insertRow(r);
  for (int c = 0; c < 14; ++c) pairs_->setItem(r, c, new QTableWidgetItem(cellText(v[c], c)));
}

calib::HandEyeOptions HandEyeDialog::options() const {
  calib::HandEyeOptions o;
  o.setup = static_cast<calib::HandEyeSetup>(setup_->currentData().toInt());
  o.method = calib::parseMethod(method_->currentData().toString().toStdString());
  return o;
}

void HandEyeDialog::setSetup(calib::HandEyeSetup setup) { setup_->setCurrentIndex(setup_->findData(int(setup))); }
void HandEyeDialog::setMethod(calib::HandEyeMethod method) {
  method_->setCurrentIndex(method_->findData(qs(calib::methodName(method))));
}

BoardImages HandEyeDialog::boardImages() const {
  return {folder_->text(), flanges_->text(), board_->text(), intrinsics_->text()};
}

void HandEyeDialog::setBoardImages(const BoardImages& images) {
  folder_->setText(images.folder);
  flanges_->setText(images.flange_poses);
  board_->setText(images.board);
  intrinsics_->setText(images.intrinsics);
}

void HandEyeDialog::setSessionFlange(const QString& row) { session_flange_->setText(row); }

bool HandEyeDialog::importCsv(const QString& path) {
  try {
    const std::vector<calib::PosePair> p = calib::readPosePairsCsv(path.toStdString());
    setPairs(p);
    showNote(tr("%1 pose pairs imported from %2.").arg(p.size()).arg(QFileInfo(path).fileName()), false);
    return true;
  } catch (const Error& e) {
    showNote(tr("Not imported: %1").arg(qs(e.what())), true);
    return false;
  }
}

bool HandEyeDialog::exportCsv(const QString& path) {
  try {
    const std::string text = calib::formatPosePairsCsv(pairs());
    writeFileAtomically(path.toStdString(), [&text](std::ostream& out) { out << text; });
    showNote(tr("%1 pose pairs exported to %2.").arg(pairs_->rowCount()).arg(QFileInfo(path).fileName()), false);
    return true;
  } catch (const Error& e) {
    showNote(tr("Not exported: %1").arg(qs(e.what())), true);
    return false;
  }
}

bool HandEyeDialog::saveYaml(const QString& path) {
  if (!result_) {
    showNote(tr("Compute first: there is no result to save."), true);
    return false;
  }
  try {
    const std::string text = calib::formatHandEyeYaml(*result_);
    writeFileAtomically(path.toStdString(), [&text](std::ostream& out) { out << text; });
  } catch (const Error& e) {
    showNote(tr("Not saved: %1").arg(qs(e.what())), true);
    return false;
  }
  result_path_ = path;
  showNote(tr("Saved as %1 (seamline-cli merge --hand-eye reads it).").arg(path), false);
  return true;
}

void HandEyeDialog::compute() {
  std::vector<calib::PosePair> p;
  calib::HandEyeOptions o;
  try {
    p = pairs();
    o = options();
  } catch (const Error& e) {
    showNote(tr("Not computed: %1").arg(qs(e.what())), true);
    emit computed(false);
    return;
  }
  compute_->setEnabled(false);
  showNote(tr("Computing from %1 pose pairs...").arg(p.size()), false);
  workbench_->handEye()->compute(p, o);
}

void HandEyeDialog::findBoards() {
  showNote(tr("Looking for the chessboard in the images..."), false);
  workbench_->handEye()->findBoards(boardImages());
}

std::optional<Eigen::Isometry3d> HandEyeDialog::sessionFlange() const {
  const QString text = session_flange_->text().trimmed();
  if (text.isEmpty()) return std::nullopt;
  const std::vector<Eigen::Isometry3d> poses =
      calib::parseFlangePosesCsv(text.toStdString(), "the session's flange pose");
  if (poses.size() != 1) throw Error("the session's flange pose is one row x,y,z,qw,qx,qy,qz");
  return poses.front();
}

bool HandEyeDialog::applyToSession() {
  if (!result_) {
    showNote(tr("Compute first: there is no result to apply."), true);
    return false;
  }
  std::optional<Eigen::Isometry3d> flange;
  try {
    flange = sessionFlange();
    HandEyeJobs::sessionCalibration(*result_, flange);  // the reason, here rather than in a message box
  } catch (const Error& e) {
    showNote(tr("Not applied: %1").arg(qs(e.what())), true);
    return false;
  }
  if (!workbench_->handEye()->apply(*result_, flange, result_path_)) return false;
  showNote(tr("Applied to the session: exports can use the robot frame (Edit > Undo takes it back)."), false);
  return true;
}

void HandEyeDialog::showResult() {
  const calib::HandEyeResult& r = *result_;
  summary_->setPlainText(summaryText(r));
  residuals_->setRowCount(static_cast<int>(r.poses.size()));
  for (int i = 0; i < residuals_->rowCount(); ++i) {
    const calib::PoseResidual& p = r.poses[i];
    const QString cells[5] = {QString::number(p.rotation_deg, 'f', 3), QString::number(p.translation * 1000, 'f', 3),
                              QString::number(p.leave_one_out_rotation_deg, 'f', 3),
                              QString::number(p.leave_one_out_translation * 1000, 'f', 3),
                              p.suspicious ? tr("check this pose") : QString()};
    for (int c = 0; c < 5; ++c) residuals_->setItem(i, c, new QTableWidgetItem(cells[c]));
  }
  // The first flagged pose in sight in both tables: the row to check.
  for (int i = 0; i < residuals_->rowCount(); ++i)
    if (r.poses[i].suspicious) {
      residuals_->scrollToItem(residuals_->item(i, 4));
      if (i < pairs_->rowCount()) pairs_->selectRow(i);
      break;
    }
  save_->setEnabled(true);
  apply_->setEnabled(true);
  QString text = tr("rms %1 deg, %2 mm over %3 poses (%4).")
                     .arg(r.rms_rotation_deg, 0, 'f', 3)
                     .arg(r.rms_translation * 1000, 0, 'f', 3)
                     .arg(r.poses.size())
                     .arg(qs(calib::methodName(r.method)));
  for (const auto& w : r.warnings) text += " " + qs(w);
  showNote(text, !r.warnings.empty());
}

void HandEyeDialog::showNote(const QString& text, bool error) {
  note_is_error_ = error;
  note_->setText(text);
  note_->setStyleSheet(error ? "color: #c62828;" : QString());
}

QString HandEyeDialog::note() const { return note_->text(); }

QString HandEyeDialog::askFile(const QString& title, const QString& filter, bool save) {
  return save ? QFileDialog::getSaveFileName(this, title, QString(), filter)
              : QFileDialog::getOpenFileName(this, title, QString(), filter);
}

}  // namespace seamline::app
