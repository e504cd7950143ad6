// The hand-eye dialog through the real widgets (QtTest, under xvfb-run): pose
// pairs of the virtual robot imported from a CSV and computed off the UI thread
// equal the engine's calibrateHandEye() and recover the true camera-in-flange
// within the issue's 0.1 deg and 1 mm; a pose with a robot error is flagged;
// chessboard images of a folder give the pairs and the camera within 0.2 deg and
// 2 mm; the result saved as the YAML `merge --hand-eye` reads and applied to the
// session (eye-in-hand with the cloud's flange pose, eye-to-hand as it is) as
// one undo step; bad cells, files and folders are reported in the dialog.
#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <memory>
#include <random>

#include "app/dialogs/hand_eye_dialog.h"
#include "app/jobs/job_gate.h"
#include "app/tools/hand_eye_tool.h"
#include "app/workbench.h"
#include "calib/hand_eye_case.h"
#include "calib/hand_eye_io.h"
#include "calib/pose_math.h"
#include "gui/gui_support.h"
#include "sim/chessboard.h"
#include "sim/scenes.h"
#include "sim/virtual_robot.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::answerNextFileDialog;
using seamline::testing::tempPath;

namespace {
using seamline::testing::issuePosePairs;
using seamline::testing::posePairsOf;

void write(const QString& path, const std::string& text) { std::ofstream(path.toStdString()) << text; }

double degOff(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return calib::poseDifference(a, b).rotation * 180 / M_PI;
}
double mmOff(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return calib::poseDifference(a, b).translation * 1000;
}
}  // namespace

class HandEyeDialogTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }
  HandEyeDialog& dialog() { return *w().tool<HandEyeTool>()->dialog(); }
  QTableWidget* table(const char* name) { return dialog().findChild<QTableWidget*>(name); }
  QPushButton* button(const char* name) { return dialog().findChild<QPushButton*>(name); }

  bool computeThroughTheButton() {
    QSignalSpy done(&dialog(), &HandEyeDialog::computed);
    button("compute")->click();
    if (done.isEmpty() && !done.wait(60000)) return false;
    return done.front().front().toBool();
  }

 private slots:
  void init() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
  }

  void cleanup() { seamline::testing::closeMainWindow(window_); }

  void importedPairsComputeAsTheEngineAndTheTruth() {
    const sim::SimulatedPairs d = issuePosePairs(false, 3);
    const QString csv = tempPath("pairs.csv");
    write(csv, "# the virtual robot's\n" + calib::formatPosePairsCsv(posePairsOf(d)));
    w().action("actionHandEye")->trigger();
    QVERIFY(dialog().isVisible());
    QVERIFY(!dialog().isModal());
    answerNextFileDialog(csv);
    button("importCsv")->click();
    QCOMPARE(table("pairs")->rowCount(), 15);
    // mm in the table, to the CSV's nanometre.
    QVERIFY(std::abs(table("pairs")->item(0, 0)->text().toDouble() - d.flange[0].translation().x() * 1000) < 1e-5);

    // Off the UI thread, through the workbench's gate.
    QSignalSpy started(w().workbench()->jobs(), &JobGate::started);
    QVERIFY(computeThroughTheButton());
    QCOMPARE(started.size(), 1);
    QCOMPARE(started.front().front().value<JobKind>(), JobKind::HandEye);
    const calib::HandEyeResult engine =
        calib::calibrateHandEye(calib::readPosePairsCsv(csv.toStdString()), calib::HandEyeOptions{});
    const calib::HandEyeResult& got = *dialog().result();
    QVERIFY2(degOff(got.hand_eye, engine.hand_eye) < 1e-5,
             qPrintable(QString::number(degOff(got.hand_eye, engine.hand_eye))));
    QVERIFY(mmOff(got.hand_eye, engine.hand_eye) < 1e-5);
    QVERIFY2(degOff(got.hand_eye, d.hand_eye) < 0.1, qPrintable(QString::number(degOff(got.hand_eye, d.hand_eye))));
    QVERIFY2(mmOff(got.hand_eye, d.hand_eye) < 1.0, qPrintable(QString::number(mmOff(got.hand_eye, d.hand_eye))));
    QCOMPARE(table("residuals")->rowCount(), 15);
    QVERIFY(dialog().findChild<QPlainTextEdit*>("summary")->toPlainText().contains("refined"));

    // A robot reading 6 mm off at pose 5 (typed into the table) is flagged.
    QTableWidgetItem* x = table("pairs")->item(4, 0);
    x->setText(QString::number(x->text().toDouble() + 6.0, 'f', 6));
    QVERIFY(computeThroughTheButton());
    QCOMPARE(table("residuals")->item(4, 4)->text(), QString("check this pose"));
    for (int r = 0; r < 15; ++r)
      if (r != 4) QVERIFY2(table("residuals")->item(r, 4)->text().isEmpty(), qPrintable(QString::number(r)));

    // Another method, and the export read back as the CLI reads it.
    dialog().setMethod(calib::HandEyeMethod::Park);
    QVERIFY(computeThroughTheButton());
    QCOMPARE(dialog().result()->method, calib::HandEyeMethod::Park);
    const QString out = tempPath("pairs-out.csv");
    QVERIFY(dialog().exportCsv(out));
    QCOMPARE(calib::readPosePairsCsv(out.toStdString()).size(), std::size_t(15));
  }

  void chessboardImagesFillThePairs() {
    const sim::Scene scene = sim::makeScene("tjoint", true);
    const sim::VirtualRobot robot = sim::makeVirtualRobot();
    const sim::ChessboardTarget board = sim::boardOnTable({-0.1, -0.22, 0.001});
    sim::ViewSpread spread;
    spread.count = 10;
    spread.seed = 31;
    std::vector<Eigen::Isometry3d> views =
        sim::spreadViews(board.world_from_board * Eigen::Vector3d(0.1, 0.0625, 0), spread);
    Eigen::Isometry3d away = views[2];
    away.linear() = away.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    views.insert(views.begin() + 3, away);  // the ceiling: no board in pose4.png
    const QString folder = tempPath("images");
    QDir().mkpath(folder);
    std::mt19937_64 rng(8);
    std::vector<Eigen::Isometry3d> flange;
    for (std::size_t i = 0; i < views.size(); ++i) {
      const sim::Camera cam = sim::withPose(sim::Camera{}, views[i]);
      sim::ImageNoise noise;
      noise.seed = i + 1;
      const sim::ColourImage img = sim::renderChessboard(&scene, board, cam, noise);
      const QImage q(reinterpret_cast<const uchar*>(img.pixels.data()), img.width, img.height, 3 * img.width,
                     QImage::Format_RGB888);
      QVERIFY(q.save(QString("%1/pose%2.png").arg(folder).arg(i + 1)));
      flange.push_back(sim::noisyPose(robot.flangeFor(cam), robot.noise, rng));
    }
    write(folder + "/../flange.csv", calib::formatFlangePosesCsv(flange));
    write(folder + "/intrinsics.yaml", "width: 640\nheight: 480\nfx: 525\nfy: 525\ncx: 319.5\ncy: 239.5\n");

    w().action("actionHandEye")->trigger();
    BoardImages input;
    input.folder = folder;
    input.flange_poses = folder + "/../flange.csv";  // the intrinsics: the folder's own
    dialog().setBoardImages(input);
    QSignalSpy found(&dialog(), &HandEyeDialog::boardsFound);
    button("findBoards")->click();
    QVERIFY(found.wait(120000));
    QVERIFY2(found.front().front().toBool(), qPrintable(dialog().note()));
    QCOMPARE(table("pairs")->rowCount(), 10);
    QVERIFY2(dialog().note().contains("10 pose pairs from 11 images"), qPrintable(dialog().note()));
    QVERIFY2(dialog().note().contains("pose4.png"), qPrintable(dialog().note()));
    QVERIFY(computeThroughTheButton());
    const double deg = degOff(dialog().result()->hand_eye, robot.hand_eye);
    const double mm = mmOff(dialog().result()->hand_eye, robot.hand_eye);
    QVERIFY2(deg < 0.2 && mm < 2.0, qPrintable(QString("%1 deg, %2 mm").arg(deg).arg(mm)));

    // One flange pose too few: the counts are named, the table is kept.
    write(folder + "/../short.csv", calib::formatFlangePosesCsv({flange.begin(), flange.end() - 1}));
    input.flange_poses = folder + "/../short.csv";
    dialog().setBoardImages(input);
    found.clear();
    button("findBoards")->click();
    QVERIFY(found.wait(60000));
    QVERIFY(!found.front().front().toBool());
    QVERIFY2(dialog().note().contains("11 images but 10 flange poses"), qPrintable(dialog().note()));
    QCOMPARE(table("pairs")->rowCount(), 10);
  }

  // Eye in hand: the camera at the cloud's flange pose, robot = F * X * camera;
  // eye to hand: X itself. Each apply is one undo step; the YAML is the one
  // `seamline-cli merge --hand-eye` reads.
  void appliedToTheSessionAsOneUndoStep() {
    const sim::SimulatedPairs d = issuePosePairs(false, 5);
    w().action("actionHandEye")->trigger();
    dialog().setPairs(posePairsOf(d));
    QVERIFY(computeThroughTheButton());
    QVERIFY(!dialog().applyToSession());  // no flange pose for the cloud
    QVERIFY2(dialog().note().contains("flange pose"), qPrintable(dialog().note()));
    QVERIFY(!session().calibration());

    const Eigen::Isometry3d F = d.flange[7];
    const Eigen::Quaterniond q(F.linear());
    dialog().setSessionFlange(QString("%1,%2,%3,%4,%5,%6,%7")
                                  .arg(F.translation().x(), 0, 'g', 17)
                                  .arg(F.translation().y(), 0, 'g', 17)
                                  .arg(F.translation().z(), 0, 'g', 17)
                                  .arg(q.w(), 0, 'g', 17)
                                  .arg(q.x(), 0, 'g', 17)
                                  .arg(q.y(), 0, 'g', 17)
                                  .arg(q.z(), 0, 'g', 17));
    const int steps = session().undoStack()->count();
    QVERIFY2(dialog().applyToSession(), qPrintable(dialog().note()));
    QCOMPARE(session().undoStack()->count(), steps + 1);
    QVERIFY(session().calibration());
    const Eigen::Isometry3d expected = F * dialog().result()->hand_eye;
    QVERIFY((session().calibration()->transform.rotation - expected.linear()).norm() < 1e-9);
    QVERIFY((session().calibration()->transform.translation - expected.translation()).norm() < 1e-9);
    session().undoStack()->undo();
    QVERIFY(!session().calibration());
    session().undoStack()->redo();
    QVERIFY(session().calibration());

    const QString yaml = tempPath("handeye.yaml");
    QVERIFY(dialog().saveYaml(yaml));
    const calib::HandEyeFile back = calib::readHandEyeFile(yaml.toStdString());
    QVERIFY(back.setup == calib::HandEyeSetup::EyeInHand);
    QVERIFY(mmOff(back.hand_eye, dialog().result()->hand_eye) < 1e-6);

    // Eye to hand: the fixed camera in the base, no flange pose needed.
    const sim::SimulatedPairs fixed = issuePosePairs(true, 6);
    dialog().setSetup(calib::HandEyeSetup::EyeToHand);
    dialog().setSessionFlange(QString());
    dialog().setPairs(posePairsOf(fixed));
    QVERIFY(computeThroughTheButton());
    QVERIFY(degOff(dialog().result()->hand_eye, fixed.hand_eye) < 0.1);
    QVERIFY(dialog().applyToSession());
    QVERIFY((session().calibration()->transform.translation - dialog().result()->hand_eye.translation()).norm() < 1e-9);
    QCOMPARE(session().undoStack()->count(), steps + 2);
  }

  void badCellsAndFilesAreReportedInTheDialog() {
    w().action("actionHandEye")->trigger();
    dialog().setPairs(posePairsOf(issuePosePairs(false, 7)));
    table("pairs")->item(1, 9)->setText("abc");
    QVERIFY(!computeThroughTheButton());
    QVERIFY2(dialog().note().contains("Row 2, column z mm: 'abc' is not a number"), qPrintable(dialog().note()));
    table("pairs")->item(1, 9)->setText("500");
    table("pairs")->item(2, 3)->setText("0.5");  // a quaternion of length 0.87
    QVERIFY(!computeThroughTheButton());
    QVERIFY2(dialog().note().startsWith("Not computed: Row 3: the flange's quaternion has length"),
             qPrintable(dialog().note()));
    const std::vector<calib::PosePair> all = posePairsOf(issuePosePairs(false, 7));
    dialog().setPairs({all.begin(), all.begin() + 2});
    QVERIFY(!computeThroughTheButton());  // the engine's reason, in the dialog
    QVERIFY2(dialog().note().contains("needs at least 3 pose pairs"), qPrintable(dialog().note()));

    const QString garbage = tempPath("garbage.csv");
    write(garbage, "1,2,3\n");
    QVERIFY(!dialog().importCsv(garbage));
    QVERIFY(dialog().noteIsError());
    QCOMPARE(table("pairs")->rowCount(), 2);              // kept
    QVERIFY(!dialog().saveYaml(tempPath("never.yaml")));  // nothing computed
    QVERIFY(!QFile::exists(tempPath("never.yaml")));
    dialog().setPairs(all);
    QVERIFY(computeThroughTheButton());
    // A folder in the way: refused, the folder untouched.
    const QString folder = tempPath("a-folder.yaml");
    QVERIFY(QDir().mkpath(folder + "/inside"));
    QVERIFY(!dialog().saveYaml(folder));
    QVERIFY(dialog().noteIsError());
    QVERIFY(QFileInfo(folder + "/inside").isDir());
    QVERIFY(!dialog().saveYaml(tempPath("no/such/folder/he.yaml")));
    QVERIFY2(dialog().note().startsWith("Not saved"), qPrintable(dialog().note()));
  }
};

SEAMLINE_GUI_TEST_MAIN(HandEyeDialogTest)
#include "test_hand_eye_dialog.moc"
