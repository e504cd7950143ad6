// File > Capture's robot poses through the real widgets (QtTest, under
// xvfb-run): the T joint captured by the camera on the virtual robot's flange
// from both sides of its web; each grab placed in the robot base by its flange
// pose and the hand-eye transform beside the one before it, one undo step each,
// drawn by capture; merged into one cloud whose detection finds both fillets in
// the robot base within 1 mm and 1 deg; a grab without a flange pose or hand-eye
// file is refused with the reason; a live grab from the simulator joins too.
#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>

#include "app/dialogs/capture_dialog.h"
#include "app/dialogs/robot_pose_grabs.h"
#include "app/line_edits.h"
#include "app/program_export.h"
#include "app/tools/capture_tool.h"
#include "app/workbench.h"
#include "calib/hand_eye_io.h"
#include "core/cloud_io.h"
#include "core/lines_file.h"
#include "gui/gui_support.h"
#include "registration/merge_scene.h"
#include "ui_capture_dialog.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::tempPath;
using seamline::testing::waitIdle;

namespace {
void write(const QString& path, const std::string& text) { std::ofstream(path.toStdString()) << text; }

// The best concave line's distance (mm) and angle (deg) to the segment a-b.
std::pair<double, double> nearestConcave(const edit::LineSet& lines, const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = (b - a).normalized(), mid = 0.5 * (a + b);
  double bestMm = 1e9, bestDeg = 90;
  for (const auto& l : lines.lines()) {
    if (!l.concave) continue;
    const Eigen::Vector3d dl = (l.p1 - l.p0).normalized(), q = mid - l.p0;
    const double mm = (q - q.dot(dl) * dl).norm() * 1000;
    if (mm < bestMm) {
      bestMm = mm;
      bestDeg = std::acos(std::min(1.0, std::abs(d.dot(dl)))) * 180 / M_PI;
    }
  }
  return {bestMm, bestDeg};
}
}  // namespace

class CaptureRobotPosesTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }
  CaptureDialog& dialog() { return *w().tool<CaptureTool>()->dialog(); }
  RobotPoseGrabs& poses() { return *dialog().robotPoses(); }

  bool placed(const std::function<void()>& act) {
    QSignalSpy done(&poses(), &RobotPoseGrabs::finished);
    act();
    if (done.isEmpty() && !done.wait(60000)) return false;
    return done.front().front().toBool();
  }

  // The virtual robot's hand-eye transform as the YAML `handeye` writes.
  QString handEyeFile(const Eigen::Isometry3d& X) {
    calib::HandEyeResult r;
    r.hand_eye = X;
    const QString path = tempPath("handeye.yaml");
    write(path, calib::formatHandEyeYaml(r));
    return path;
  }

  // Exported as they are, labelled robot, without a calibration: the cloud is in the base.
  void exportedAsTheyAre() {
    QVERIFY(!session().calibration());
    const QString lines = tempPath("merged-lines.txt");
    QVERIFY(w().workbench()->edits()->exportLines({lines, edit::LineChoice::Kept, false}));
    const LinesFile file = readLinesFile(lines.toStdString());
    QCOMPARE(file.frame, std::string("robot"));
    QVERIFY(!file.lines.empty());
    const auto& all = session().lines().lines();
    const auto firstKept = std::find_if(all.begin(), all.end(), [](const auto& l) { return l.kept; });
    QVERIFY(firstKept != all.end());
    QVERIFY((file.lines.front().p0 - firstKept->p0).norm() < 1e-6);  // no transform: the base's coordinates
    ProgramRequest program;
    program.path = tempPath("merged.mod");
    program.robot_frame = true;
    const ProgramWritten written = writeProgramFile(session(), program);
    QCOMPARE(written.frame, std::string("robot"));
    QVERIFY(QFileInfo::exists(program.path));
  }

 private slots:
  void init() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
  }

  void cleanup() { seamline::testing::closeMainWindow(window_); }

  void twoSidesMergeIntoOneCloudWithBothFillets() {
    const seamline::testing::TwoSided t = seamline::testing::twoSidedTJoint(3);
    QStringList grabs;
    for (std::size_t k = 0; k < t.clouds.size(); ++k) {
      grabs << tempPath(QString("grab%1.pcd").arg(k + 1));
      saveCloudPcd(t.clouds[k], grabs.back().toStdString());
    }
    write(tempPath("flange.csv"), calib::formatFlangePosesCsv(t.noisy_flange));
    w().action("actionCapture")->trigger();
    QVERIFY(!poses().active());  // off by default: a grab opens as a new cloud
    poses().setChecked(true);

    // Without a hand-eye file or a flange pose: refused, nothing in the session.
    QVERIFY(!placed([&] { poses().addGrab(grabs[0]); }));
    QVERIFY2(poses().message().contains("flange pose"), qPrintable(poses().message()));
    poses().setNextFlange("0,0,0,1,0,0,0");
    QVERIFY(!placed([&] { poses().addGrab(grabs[0]); }));
    QVERIFY2(poses().message().contains("hand-eye YAML"), qPrintable(poses().message()));
    QVERIFY(!session().hasCloud());

    poses().setHandEyeFile(handEyeFile(t.robot.hand_eye));
    QVERIFY(poses().importFlangePoses(tempPath("flange.csv")));
    QCOMPARE(poses().queuedPoses(), 2);
    QVERIFY2(placed([&] { poses().addGrab(grabs[0]); }), qPrintable(poses().message()));
    QVERIFY2(placed([&] { poses().addGrab(grabs[1]); }), qPrintable(poses().message()));
    QCOMPARE(poses().queuedPoses(), 0);
    QCOMPARE(poses().grabs().size(), std::size_t(2));
    QCOMPARE(session().undoStack()->count(), 2);
    const PointCloud& side = *session().cloud();
    QCOMPARE(side.size(), t.clouds[0].size() + t.clouds[1].size());
    QCOMPARE(side.views.size(), std::size_t(2));
    QVERIFY(side.robot_frame);
    QVERIFY(w().action("actionColorCapture")->isChecked());  // each capture its colour
    // In the base: the second capture's points where its flange pose puts them.
    const Eigen::Isometry3d toBase = t.noisy_flange[1] * t.robot.hand_eye;
    std::size_t checked = 0;
    for (std::size_t i = 0, j = side.views[1].begin; i < t.clouds[1].size() && checked < 50; ++i, ++j)
      if (isFinite(t.clouds[1].points[i])) {
        const Eigen::Vector3d want = toBase * t.clouds[1].points[i].cast<double>();
        QVERIFY((side.points[j].cast<double>() - want).norm() < 1e-5);
        ++checked;
      }
    QCOMPARE(checked, std::size_t(50));
    if (qEnvironmentVariableIsSet("SEAMLINE_DOCS_IMAGES")) {  // the user guide's picture of it
      dialog().hide();
      waitIdle(w());
      QVERIFY(w().grab().toImage().save(QDir(SEAMLINE_SOURCE_DIR).filePath("docs/images/robot-poses.png")));
      dialog().show();
    }

    // Undo takes the second capture away, redo brings it back.
    session().undoStack()->undo();
    QCOMPARE(session().cloud()->size(), t.clouds[0].size());
    QCOMPARE(poses().grabs().size(), std::size_t(1));
    session().undoStack()->redo();
    QCOMPARE(poses().grabs().size(), std::size_t(2));

    // Merged (refined), one more undo step, drawn in its own colours; the file is a state of the session.
    poses().setRefine(true);
    QVERIFY2(placed([&] { poses().merge(); }), qPrintable(poses().message()));
    QVERIFY2(poses().message().contains("overlap rms"), qPrintable(poses().message()));
    QCOMPARE(session().undoStack()->count(), 3);
    QVERIFY(w().action("actionColorRgb")->isChecked() || w().action("actionColorHeight")->isChecked());
    QVERIFY(QFileInfo::exists(session().sources().front().path));
    QCOMPARE(loadCloud(session().sources().front().path.toStdString()).views.size(), std::size_t(2));

    w().action("actionDetect")->trigger();
    waitIdle(w());
    for (const auto& edge : t.scene.edges) {
      if (!edge.seam) continue;
      const auto [mm, deg] =
          nearestConcave(session().lines(), t.robot.base_from_world * edge.p0, t.robot.base_from_world * edge.p1);
      qInfo("fillet in the base: %.3f mm, %.3f deg", mm, deg);
      QVERIFY2(mm < 1.0 && deg < 1.0, qPrintable(QString("%1 mm, %2 deg").arg(mm).arg(deg)));
    }

    exportedAsTheyAre();
  }

  // The grab button of the simulator joins the robot poses too (identity pose and
  // transform: the capture as the camera saw it).
  void aLiveGrabJoinsTheRobotPoses() {
    w().action("actionCapture")->trigger();
    dialog().setBackend("sim");
    dialog().setDevice("tjoint");
    QTest::qWait(600);  // the pause after typing opens the source
    dialog().ui()->captureFolder->setText(tempPath("grabs"));
    poses().setChecked(true);
    poses().setHandEyeFile(handEyeFile(Eigen::Isometry3d::Identity()));
    poses().setNextFlange("0,0,0,1,0,0,0");
    dialog().ui()->frames->setValue(1);
    QSignalSpy done(&poses(), &RobotPoseGrabs::finished);
    dialog().ui()->grabButton->click();
    QVERIFY(done.wait(120000));
    QVERIFY2(done.front().front().toBool(), qPrintable(poses().message()));
    QCOMPARE(poses().grabs().size(), std::size_t(1));
    QCOMPARE(session().undoStack()->count(), 1);
    QVERIFY(session().cloud()->size() > 100000);
    dialog().close();
  }
};

SEAMLINE_GUI_TEST_MAIN(CaptureRobotPosesTest)
#include "test_capture_robot_poses.moc"
