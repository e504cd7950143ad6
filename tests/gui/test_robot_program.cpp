// Torch poses and robot programs in the workbench (issue 24), through the real
// widgets under xvfb-run: the headless `seamline --export-program` for each
// format and its errors, File > Export robot program against what
// `seamline-cli poses` writes for the same seams (byte for byte), the Poses
// panel's edits as undo steps, and the weld settings through a saved session.
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QTest>

#include <memory>

#include "app/dialogs/program_export_dialog.h"
#include "app/panels/poses_panel.h"
#include "app/program_export.h"
#include "app/tools/poses_tool.h"
#include "app/workbench.h"
#include "calib/calibration_file.h"
#include "core/cloud_io.h"
#include "core/lines_file.h"
#include "gui/gui_support.h"
#include "poses/poses_file.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::answerNextFileDialog;
using seamline::testing::answerNextMessageBox;
using seamline::testing::sourcePath;
using seamline::testing::tempPath;
using seamline::testing::waitIdle;

namespace {

const QString kCorner = "data/samples/corner_kinect.pcd";
const QString kTJoint = "data/samples/tjoint_kinect.pcd";

using Run = seamline::testing::ProgramRun;
Run workbench(const QStringList& args) { return seamline::testing::runProgram("seamline", args); }
Run cli(const QStringList& args) { return seamline::testing::runProgram("seamline-cli", args); }
QByteArray slurp(const QString& path) { return seamline::testing::fileBytes(path); }

void write(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(bytes);
}

struct Format {
  poses::ProgramFormat format;
  const char* name;       // seamline-cli poses --format
  const char* extension;  // what the workbench tells it by
};
const Format kFormats[] = {{poses::ProgramFormat::rapid, "rapid", ".mod"},
                           {poses::ProgramFormat::urscript, "urscript", ".script"},
                           {poses::ProgramFormat::csv, "csv", ".csv"},
                           {poses::ProgramFormat::poses, "poses", ".txt"}};

// The concave lines of a lines file, as the workbench keeps them after a
// detection (a new seam is kept when it is concave), written by the same writer.
QString keptLinesOf(const QString& all, const QString& out) {
  LinesFile file = readLinesFile(all.toStdString());
  LinesFile kept;
  kept.frame = file.frame;
  for (const auto& l : file.lines)
    if (l.concave) kept.lines.push_back(l);
  writeLinesFile(kept, out.toStdString());
  return out;
}

}  // namespace

class PosesTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }
  PosesTool& tool() { return *w().tool<PosesTool>(); }
  PosesPanel& panel() { return *tool().panel(); }

  void openAndDetect(const QString& relative) {
    if (session().isModified() && session().hasCloud()) answerNextMessageBox("unsavedBox", QMessageBox::Discard);
    answerNextFileDialog(sourcePath(relative));
    w().action("actionOpenCloud")->trigger();
    waitIdle(w());
    QVERIFY2(session().hasCloud(), qPrintable(w().lastError()));
    w().action("actionDetect")->trigger();
    waitIdle(w());
    QVERIFY2(session().result(), qPrintable(w().lastError()));
  }

  // A committed edit, as a person makes it: the text typed, then Enter.
  static void type(QDoubleSpinBox* spin, double value) {
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, QString::number(value));
    QTest::keyClick(spin, Qt::Key_Return);
  }

  // File > Export robot program through its dialog; the dialog's refusal, or "".
  QString exportThroughTheDialog(const QString& path, poses::ProgramFormat format, bool robot) {
    w().action("actionExportProgram")->trigger();
    ProgramExportDialog* dialog = tool().exportDialog();
    if (!dialog || !dialog->isVisible()) return "no dialog";
    dialog->findChild<QComboBox*>("format")->setCurrentIndex(
        dialog->findChild<QComboBox*>("format")->findData(static_cast<int>(format)));
    dialog->findChild<QLineEdit*>("path")->setText(path);
    dialog->findChild<QRadioButton*>(robot ? "robotFrame" : "sensorFrame")->setChecked(true);
    dialog->findChild<QDialogButtonBox*>("buttons")->button(QDialogButtonBox::Save)->click();
    QApplication::processEvents();
    const QString refusal = dialog->refusal();
    if (!refusal.isEmpty()) dialog->reject();
    QApplication::processEvents();
    return refusal;
  }

  // Every format from the dialog equals seamline-cli poses on `lines` with `flags`.
  void compareWithTheCli(const QString& lines, const QStringList& flags, bool robot, const QString& tag) {
    for (const Format& f : kFormats) {
      const QString gui = tempPath(tag + "-gui" + f.extension), ref = tempPath(tag + "-cli" + f.extension);
      QCOMPARE(exportThroughTheDialog(gui, f.format, robot), QString());
      QVERIFY2(QFile::exists(gui), qPrintable(w().lastError()));
      const Run r = cli(QStringList{"poses", lines, "-o", ref, "--format", f.name, "--source",
                                    QString::fromStdString(programSource(session()))} +
                        flags);
      QVERIFY2(r.code == 0, qPrintable(r.err));
      QCOMPARE(slurp(gui), slurp(ref));
    }
  }

 private slots:
  void init() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
  }

  void cleanup() { seamline::testing::closeMainWindow(window_); }

  // seamline CLOUD --detect --export-program OUT for each format: exit 0, and the
  // file seamline-cli detect-edges + poses write for the same (kept) seams.
  void headlessExportForEachFormat() {
    const QString cloud = sourcePath(kTJoint);
    const QString all = tempPath("headless-all-lines.txt");
    const Run detect = cli({"detect-edges", cloud, "-o", all});
    QVERIFY2(detect.code == 0, qPrintable(detect.err));
    const QString kept = keptLinesOf(all, tempPath("headless-kept-lines.txt"));
    for (const Format& f : kFormats) {
      const QString out = tempPath(QString("headless") + f.extension),
                    ref = tempPath(QString("headless-cli") + f.extension);
      const Run r = workbench({cloud, "--detect", "--export-program", out});
      QVERIFY2(r.code == 0, qPrintable(r.err));
      QVERIFY2(r.out.contains("seam(s)") && r.out.contains(out), qPrintable(r.out));
      const Run c = cli({"poses", kept, "-o", ref, "--format", f.name, "--source", cloud});
      QVERIFY2(c.code == 0, qPrintable(c.err));
      QCOMPARE(slurp(out), slurp(ref));
    }
    // The poses file holds the sample's one fillet, in the sensor frame.
    const poses::PoseSet set = poses::readPosesFile(tempPath("headless.txt").toStdString());
    QCOMPARE(set.frame, std::string("sensor"));
    QCOMPARE(set.seams.size(), std::size_t(1));
  }

  // Exit 1 with the reason on stderr, and an existing file as it was: an unknown
  // extension, a cloud without seams, a file that cannot be written.
  void headlessExportErrorsKeepTheOldFile() {
    const QByteArray old = "an older program\n";
    const QString unknown = tempPath("program.prg");
    write(unknown, old);
    Run r = workbench({sourcePath(kTJoint), "--detect", "--export-program", unknown});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains(".mod") && r.err.contains("program.prg"), qPrintable(r.err));
    QCOMPARE(slurp(unknown), old);

    // A flat plate: no seam to weld.
    PointCloud plate;
    for (int i = 0; i < 200; ++i)
      for (int j = 0; j < 200; ++j) plate.points.emplace_back(-0.15f + 0.0015f * i, -0.15f + 0.0015f * j, 0.8f);
    const QString plateFile = tempPath("plate.pcd");
    saveCloudPcd(plate, plateFile.toStdString());
    const QString none = tempPath("none.mod");
    write(none, old);
    r = workbench({plateFile, "--detect", "--export-program", none});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("no seam"), qPrintable(r.err));
    QCOMPARE(slurp(none), old);

    // Under a file, not a folder: the write fails; the file above stays.
    const QString blocker = tempPath("a-file");
    write(blocker, old);
    r = workbench({sourcePath(kTJoint), "--detect", "--export-program", blocker + "/program.mod"});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("cannot write the program"), qPrintable(r.err));
    QCOMPARE(slurp(blocker), old);

    // A session file that does not parse fails before the event loop runs: the
    // run still ends, exit 1 with the reason (it used to wait forever).
    const QString bad = tempPath("bad.seamline");
    write(bad, R"({"version": 1, "clouds": [], "lines": [], "paths": [{"id": 0, "kind": "spiral", "points": []}]})");
    const QString kept = tempPath("kept.mod");
    write(kept, old);
    r = workbench({bad, "--export-program", kept});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("'spiral' is not a kind of path"), qPrintable(r.err));
    QCOMPARE(slurp(kept), old);
  }

  // File > Export robot program: every format equals seamline-cli poses on the
  // lines file exported from the same session, byte for byte, in the sensor frame
  // with changed defaults and in the robot frame through the session's
  // calibration; the robot frame without a calibration is refused in the dialog.
  void guiExportEqualsTheCli() {
    openAndDetect(kCorner);
    type(panel().defaultField(PosesPanel::WorkAngle), 10);
    type(panel().defaultField(PosesPanel::TravelAngle), -5);
    type(panel().defaultField(PosesPanel::Step), 20);
    type(panel().defaultField(PosesPanel::Approach), 40);
    QCOMPARE(session().weld().defaults.work_angle_deg, 10.0);
    QCOMPARE(session().weld().defaults.step, 0.02);
    const QStringList flags{"--work-angle", "10", "--travel-angle", "-5", "--step", "0.02", "--standoff", "0.04"};

    const QString refused = tempPath("refused.mod");
    const QString why = exportThroughTheDialog(refused, poses::ProgramFormat::rapid, true);
    QVERIFY2(why.contains("calibration"), qPrintable(why));
    QVERIFY(!QFile::exists(refused));

    const QString sensorLines = tempPath("sensor-lines.txt");
    QVERIFY(w().workbench()->edits()->exportLines({sensorLines, edit::LineChoice::Kept, false}));
    compareWithTheCli(sensorLines, flags, false, "sensor");

    calib::CalibrationFile c;
    c.transform.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.4, 1).normalized()).toRotationMatrix();
    c.transform.translation = Eigen::Vector3d(0.9, -0.3, 0.45);
    const QString yaml = tempPath("calibration.yaml");
    calib::writeCalibrationFile(c, yaml.toStdString());
    QVERIFY(w().workbench()->calibration()->load(yaml));
    const QString robotLines = tempPath("robot-lines.txt");
    QVERIFY(w().workbench()->edits()->exportLines({robotLines, edit::LineChoice::Kept, true}));
    compareWithTheCli(robotLines, flags, true, "robot");
    QVERIFY(slurp(tempPath("robot-gui.txt")).contains("# frame: robot"));
  }

  // Every edit in the Poses panel is one undo step, and undo/redo return the
  // settings (and the fields) exactly; a seam's own settings and its reverse
  // reach the program.
  void posesPanelEditsUndoAndRedo() {
    openAndDetect(kCorner);
    QUndoStack* undo = session().undoStack();
    const int base = undo->count();
    const WeldSettings before = session().weld();
    type(panel().defaultField(PosesPanel::WorkAngle), 12.5);
    QCOMPARE(undo->count(), base + 1);
    QCOMPARE(session().weld().defaults.work_angle_deg, 12.5);
    undo->undo();
    QVERIFY(session().weld() == before);
    QCOMPARE(panel().defaultField(PosesPanel::WorkAngle)->value(), 0.0);
    undo->redo();
    QCOMPARE(session().weld().defaults.work_angle_deg, 12.5);

    // The first line gets its own settings: reversed, a 30 mm step, a 70 mm retreat.
    const edit::EditableLine line = session().lines().lines().front();
    session().setSelection({line.uid});
    QCOMPARE(panel().shownSeam(), line.uid);
    QVERIFY(!panel().seamField(PosesPanel::Step)->isEnabled());
    panel().ownSettings()->click();
    QVERIFY(session().weld().hasOwn(line.uid));
    QCOMPARE(session().weld().forSeam(line.uid).pose.work_angle_deg, 12.5);  // starts from the defaults
    type(panel().seamField(PosesPanel::Step), 30);
    type(panel().seamField(PosesPanel::Retreat), 70);
    panel().reverse()->click();
    QCOMPARE(undo->count(), base + 5);
    const poses::SeamSettings own = session().weld().forSeam(line.uid);
    QCOMPARE(own.pose.step, 0.03);
    QCOMPARE(own.pose.retreat_standoff, 0.07);
    QVERIFY(own.reverse);
    QCOMPARE(session().weld().defaults.step, poses::PoseOptions().step);  // the defaults did not move

    // The program: the reversed seam starts at the line's p1, its retreat 70 mm back.
    const poses::PoseSet set = programPoses(session(), ProgramRequest{});
    const poses::SeamPoses& seam = set.seams.front();
    QVERIFY((seam.poses[1].position - line.p1).norm() < 1e-6);
    QVERIFY((seam.poses[seam.poses.size() - 2].position - line.p0).norm() < 1e-6);
    QVERIFY(std::abs((seam.poses.back().position - seam.poses[seam.poses.size() - 2].position).norm() - 0.07) < 1e-9);
    QVERIFY(std::abs((seam.poses[0].position - seam.poses[1].position).norm() - poses::PoseOptions().standoff) < 1e-9);

    // A program name that RAPID refuses is not applied, and says why.
    panel().toolName()->setText("1bad name");
    emit panel().toolName()->editingFinished();
    QVERIFY2(panel().message().contains("identifier"), qPrintable(panel().message()));
    QCOMPARE(session().weld().program.tool, poses::ProgramOptions().tool);
    QCOMPARE(undo->count(), base + 5);

    for (int i = 0; i < 5; ++i) undo->undo();
    QVERIFY(session().weld() == before);
    QVERIFY(!panel().ownSettings()->isChecked());
    for (int i = 0; i < 5; ++i) undo->redo();
    QVERIFY(session().weld().forSeam(line.uid) == own);
    QVERIFY(panel().reverse()->isChecked());
    QCOMPARE(panel().seamField(PosesPanel::Step)->value(), 30.0);
  }

  // The weld settings through a saved session opened in a fresh window (after
  // its re-detection): defaults, the program's names, a seam's own settings.
  void weldSettingsKeptInTheSession() {
    openAndDetect(kCorner);
    type(panel().defaultField(PosesPanel::TravelAngle), 7);
    panel().toolName()->setText("tTorch2");
    emit panel().toolName()->editingFinished();
    type(panel().weldSpeed(), 12);
    const edit::EditableLine line = session().lines().lines().front();
    session().setSelection({line.uid});
    panel().ownSettings()->click();
    type(panel().seamField(PosesPanel::WorkAngle), -8);
    panel().reverse()->click();
    const WeldSettings saved = session().weld();
    QCOMPARE(saved.program.tool, std::string("tTorch2"));
    QCOMPARE(saved.program.weld_speed, 0.012);
    const QString file = tempPath("weld.seamline");
    QVERIFY(w().workbench()->documents()->saveSession(file));
    const poses::PoseSet program = programPoses(session(), ProgramRequest{});

    seamline::testing::closeMainWindow(window_);
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
    w().workbench()->documents()->openSession(file, false);
    waitIdle(w());
    QVERIFY2(session().result(), qPrintable(w().lastError()));
    QVERIFY(session().weld().defaults == saved.defaults);
    QVERIFY(session().weld().program == saved.program);
    QCOMPARE(session().weld().seams.size(), std::size_t(1));
    const int uid = session().weld().seams.begin()->first;
    const edit::EditableLine* found = session().lines().find(uid);
    QVERIFY(found && (found->p0 - line.p0).norm() < 1e-9);  // on the same seam
    QVERIFY(session().weld().seams.begin()->second == saved.seams.at(line.uid));
    const poses::PoseSet again = programPoses(session(), ProgramRequest{});
    QCOMPARE(poses::formatPosesFile(again), poses::formatPosesFile(program));
  }
};

SEAMLINE_GUI_TEST_MAIN(PosesTest)
#include "test_robot_program.moc"
