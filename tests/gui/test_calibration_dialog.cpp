// The calibration dialog through the real widgets (QtTest, under xvfb-run): the
// pairs imported from a CSV and computed off the UI thread equal the engine's
// calibrate() and recover the true transform; a mismeasured pair is flagged;
// a sensor point picked in the view snaps to the detected corner; the YAML
// saved and loaded again, applied to the session and kept by the session file.
#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QCheckBox>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

#include <Eigen/Geometry>

#include <fstream>
#include <memory>
#include <random>

#include "app/dialogs/calibration_dialog.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "calib/horn.h"
#include "edges/edge_types.h"
#include "gui/gui_support.h"
#include "ui_calibration_dialog.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::answerNextFileDialog;
using seamline::testing::sourcePath;
using seamline::testing::tempPath;
using seamline::testing::waitIdle;

namespace {
// The true sensor-to-robot transform of the tests: a robot 1.2 m away, turned 30 deg.
SimilarityTransform truth() {
  SimilarityTransform t;
  t.rotation = (Eigen::AngleAxisd(0.52, Eigen::Vector3d(0.2, 0.3, 0.93).normalized())).toRotationMatrix();
  t.translation = {0.85, -0.40, 0.62};
  return t;
}

// Eight control points spread over a 40 cm part, robot side measured with 0.2 mm noise.
std::vector<calib::PointPair> pairsWithNoise(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.0002);
  const SimilarityTransform t = truth();
  std::vector<calib::PointPair> out;
  const double xs[] = {-0.2, 0.2}, ys[] = {-0.15, 0.15}, zs[] = {0.6, 0.9};
  for (double x : xs)
    for (double y : ys)
      for (double z : zs) {
        calib::PointPair p;
        p.sensor = {x, y, z};
        p.robot = t.apply(p.sensor) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        out.push_back(p);
      }
  return out;
}
}  // namespace

class CalibrationDialogTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }
  CalibrationDialog& dialog() { return *w().calibrationDialog(); }

  bool computeThroughTheButton() {
    QSignalSpy done(&dialog(), &CalibrationDialog::computed);
    dialog().ui()->compute->click();
    if (done.isEmpty() && !done.wait(30000)) return false;
    return done.front().front().toBool();
  }

 private slots:
  void init() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
  }

  void cleanup() { seamline::testing::closeMainWindow(window_); }

  void importedPairsComputeAsTheEngineAndTheTruth() {
    // The seed data (tests/gui/data; its header says how it was made: the truth() below plus noise).
    const QString csv = sourcePath("tests/gui/data/calibration-pairs.csv");
    const auto pairs = calib::readPairsCsv(csv.toStdString());
    QCOMPARE(pairs.size(), std::size_t(8));
    w().findChild<QAction*>("actionCalibration")->trigger();
    QVERIFY(dialog().isVisible());
    QVERIFY(!dialog().isModal());
    answerNextFileDialog(csv);
    dialog().ui()->importCsv->click();
    QCOMPARE(dialog().ui()->pairs->rowCount(), int(pairs.size()));
    QCOMPARE(dialog().ui()->pairs->item(0, 0)->data(Qt::EditRole).toDouble(), -200.0);  // mm in the table
    QVERIFY(computeThroughTheButton());
    const calib::CalibrationFile engine = calib::calibrate(pairs, calib::CalibrationOptions{});
    const auto& got = *dialog().result();
    // The table keeps micrometres: the same transform to well under a micrometre.
    QVERIFY((got.transform.rotation - engine.transform.rotation).norm() < 1e-5);
    QVERIFY((got.transform.translation - engine.transform.translation).norm() < 1e-6);
    QVERIFY(std::abs(got.rms - engine.rms) < 1e-6);
    // And the truth within the noise: 0.05 deg and 0.5 mm.
    const Eigen::AngleAxisd off(got.transform.rotation * truth().rotation.transpose());
    QVERIFY2(off.angle() * 180 / M_PI < 0.05, qPrintable(QString::number(off.angle() * 180 / M_PI)));
    QVERIFY((got.transform.translation - truth().translation).norm() < 0.0005);
    QCOMPARE(got.transform.scale, 1.0);
    QCOMPARE(dialog().ui()->residuals->rowCount(), int(pairs.size()));
    QVERIFY(dialog().ui()->transform->text().contains("quaternion"));
    QVERIFY(dialog().ui()->transform->text().contains("axis-angle"));
    QVERIFY(dialog().ui()->transform->text().contains(QString::number(got.rms * 1000, 'f', 3)));

    // A mismeasured pair (8 mm off) is flagged in the residual table.
    auto bad = pairs;
    bad[3].robot.x() += 0.008;
    dialog().setPairs(bad);
    QVERIFY(computeThroughTheButton());
    QCOMPARE(dialog().ui()->residuals->item(3, 12)->text(), QString("check this pair"));
    for (int r = 0; r < int(bad.size()); ++r)
      if (r != 3) QVERIFY(dialog().ui()->residuals->item(r, 12)->text().isEmpty());

    // Scale on request.
    dialog().ui()->estimateScale->setChecked(true);
    QVERIFY(computeThroughTheButton());
    QVERIFY(dialog().result()->transform.scale != 1.0);

    // Export the CSV and read it back; a bad cell names its pair.
    const QString out = tempPath("pairs-out.csv");
    QVERIFY(dialog().exportCsv(out));
    QCOMPARE(calib::readPairsCsv(out.toStdString()).size(), bad.size());
    dialog().ui()->pairs->item(2, 4)->setData(Qt::EditRole, QString("x"));
    QVERIFY(!computeThroughTheButton());
    QVERIFY2(dialog().note().contains("pair 3"), qPrintable(dialog().note()));
    // Collinear points: the engine's reason, in the dialog.
    std::vector<calib::PointPair> line(4);
    for (int i = 0; i < 4; ++i) line[i].sensor = line[i].robot = Eigen::Vector3d(0.1 * i, 0, 1);
    dialog().setPairs(line);
    QVERIFY(!computeThroughTheButton());
    QVERIFY2(dialog().note().startsWith("Not computed"), qPrintable(dialog().note()));
  }

  // A pair left out with weight 0 in the CSV stays out in the dialog: it shows,
  // edits, imports and exports the weight, and computes what `seamline-cli
  // calibrate` computes from the same file (its rms without the left-out pair).
  void aPairWithWeightZeroIsLeftOutAsByTheCli() {
    auto pairs = pairsWithNoise(11);
    pairs[3].robot.x() += 0.010;  // 10 mm off: excluded by the operator
    pairs[3].weight = 0;
    const QString csv = tempPath("weighted-pairs.csv");
    calib::writePairsCsv(pairs, csv.toStdString());
    const QString yaml = tempPath("weighted-cli.yaml");
    QCOMPARE(QProcess::execute(QStringLiteral(SEAMLINE_BINARY_DIR "/bin/seamline-cli"), {"calibrate", csv, "-o", yaml}),
             0);
    const calib::CalibrationFile cli = calib::readCalibrationFile(yaml.toStdString());

    w().findChild<QAction*>("actionCalibration")->trigger();
    answerNextFileDialog(csv);
    dialog().ui()->importCsv->click();
    QCOMPARE(dialog().ui()->pairs->rowCount(), int(pairs.size()));
    QCOMPARE(dialog().ui()->pairs->columnCount(), 7);
    QCOMPARE(dialog().ui()->pairs->item(3, 6)->data(Qt::EditRole).toDouble(), 0.0);
    QCOMPARE(dialog().ui()->pairs->item(2, 6)->data(Qt::EditRole).toDouble(), 1.0);
    QVERIFY(computeThroughTheButton());
    const auto& got = *dialog().result();
    QVERIFY((got.transform.rotation - cli.transform.rotation).norm() < 1e-5);
    QVERIFY((got.transform.translation - cli.transform.translation).norm() < 1e-6);
    QVERIFY2(std::abs(got.rms - cli.rms) < 1e-6, qPrintable(QString("%1 vs %2").arg(got.rms).arg(cli.rms)));
    QVERIFY2(got.rms < 0.0005, qPrintable(QString::number(got.rms)));  // the 10 mm pair is not in it
    QCOMPARE(dialog().ui()->residuals->item(3, 12)->text(), QString("left out (weight 0)"));
    QVERIFY(dialog().ui()->transform->text().contains("1 left out"));

    // Exported with the column, and read back as the CLI reads it.
    const QString out = tempPath("weighted-out.csv");
    QVERIFY(dialog().exportCsv(out));
    const auto back = calib::readPairsCsv(out.toStdString());
    QCOMPARE(back[3].weight, 0.0);
    QCOMPARE(back[0].weight, 1.0);

    // Typed back to 1, the pair is used and flagged.
    dialog().ui()->pairs->item(3, 6)->setData(Qt::EditRole, 1.0);
    QVERIFY(computeThroughTheButton());
    QCOMPARE(dialog().ui()->residuals->item(3, 12)->text(), QString("check this pair"));
    QVERIFY(dialog().result()->rms > 0.002);
    // A negative weight names its pair.
    dialog().ui()->pairs->item(1, 6)->setData(Qt::EditRole, -1.0);
    QVERIFY(!computeThroughTheButton());
    QVERIFY2(dialog().note().contains("pair 2, weight"), qPrintable(dialog().note()));
  }

  // Apply, Load and Clear are undo steps: the robot frame comes and goes with them.
  void calibrationChangesAreUndoSteps() {
    w().action("actionCalibration")->trigger();
    dialog().setPairs(pairsWithNoise(5));
    QVERIFY(computeThroughTheButton());
    QUndoStack* undo = session().undoStack();
    const int steps = undo->count();
    dialog().ui()->apply->click();
    QVERIFY(session().calibration());
    QCOMPARE(undo->count(), steps + 1);
    QVERIFY(w().action("actionClearCalibration")->isEnabled());
    w().action("actionClearCalibration")->trigger();
    QVERIFY(!session().calibration());
    undo->undo();
    QVERIFY(session().calibration());
    QVERIFY((session().calibration()->transform.translation - dialog().result()->transform.translation).norm() < 1e-12);
    undo->undo();
    QVERIFY(!session().calibration());
    QVERIFY(!w().action("actionClearCalibration")->isEnabled());
    const QString yaml = tempPath("undo-calib.yaml");
    QVERIFY(dialog().saveYaml(yaml));
    QVERIFY(w().workbench()->calibration()->load(yaml));
    QVERIFY(session().calibration());
    QVERIFY(undo->undoText().startsWith("Load the calibration"));
    undo->undo();
    QVERIFY(!session().calibration());
  }

  void sensorPointPickedInTheViewSnapsToTheCorner() {
    w().workbench()->documents()->openClouds({sourcePath("data/samples/corner_kinect.pcd")});
    waitIdle(w());
    w().workbench()->detection()->detect();
    waitIdle(w());
    QVERIFY(session().result() && !session().result()->corners.empty());
    const Eigen::Vector3d corner = session().result()->corners.front().point;
    w().view()->renderFull();
    w().findChild<QAction*>("actionCalibration")->trigger();
    dialog().ui()->addRow->click();
    dialog().ui()->pickSensor->click();
    QCOMPARE(w().view()->pickPurpose(), PickPurpose::SensorPoint);
    // A few pixels beside the corner, as a hand clicks.
    const QPoint at = w().view()->screenPosition(corner) + QPoint(4, 3);
    QTest::mouseClick(w().view()->vtkWidget(), Qt::LeftButton, Qt::NoModifier, at);
    QApplication::processEvents();
    QVERIFY2(dialog().note().contains("snapped to corner 0"), qPrintable(dialog().note()));
    QVERIFY(!dialog().ui()->pickSensor->isChecked());
    const auto pairs = dialog().pairs();
    QCOMPARE(pairs.size(), std::size_t(1));
    QVERIFY((pairs[0].sensor - corner).norm() < 1e-6);  // the table keeps micrometres
    // Far from every corner and line end: the picked point itself.
    dialog().ui()->pickSensor->click();
    const auto& cloud = *session().cloud();
    Eigen::Vector3d far = corner;
    for (std::size_t i = 0; i < cloud.size(); i += 97)
      if (isFinite(cloud.points[i]) && (cloud.points[i].cast<double>() - corner).norm() > 0.12) {
        far = cloud.points[i].cast<double>();
        if (w().view()->screenPosition(far).x() > 0) break;
      }
    QTest::mouseClick(w().view()->vtkWidget(), Qt::LeftButton, Qt::NoModifier, w().view()->screenPosition(far));
    QApplication::processEvents();
    QVERIFY2(
        dialog().note().contains("no corner or line end within 15 mm") || dialog().note().contains("snapped to line"),
        qPrintable(dialog().note()));
  }

  void savedLoadedAppliedAndKeptBySession() {
    w().workbench()->documents()->openClouds({sourcePath("data/samples/corner_kinect.pcd")});
    waitIdle(w());
    const auto pairs = pairsWithNoise(11);
    w().findChild<QAction*>("actionCalibration")->trigger();
    dialog().setPairs(pairs);
    QVERIFY(computeThroughTheButton());
    const calib::CalibrationFile computed = *dialog().result();
    const QString yaml = tempPath("calibration.yaml");
    QVERIFY(dialog().saveYaml(yaml));
    const calib::CalibrationFile file = calib::readCalibrationFile(yaml.toStdString());
    QVERIFY((file.transform.rotation - computed.transform.rotation).norm() < 1e-9);
    // A fresh dialog loads it back, pairs included.
    dialog().setPairs({});
    QVERIFY(dialog().loadYaml(yaml));
    QCOMPARE(dialog().ui()->pairs->rowCount(), int(pairs.size()));
    QVERIFY((dialog().result()->transform.translation - computed.transform.translation).norm() < 1e-9);
    QVERIFY(!session().calibration());
    dialog().ui()->apply->click();
    QVERIFY(session().calibration());
    QVERIFY((session().calibration()->transform.translation - computed.transform.translation).norm() < 1e-9);
    QVERIFY(dialog().loadYaml("/nonexistent/c.yaml") == false);
    QVERIFY(dialog().note().contains("c.yaml"));
    // The session file keeps it.
    const QString file_path = tempPath("calibrated.seamline");
    QVERIFY(w().workbench()->documents()->saveSession(file_path));
    session().markSaved();
    window_ = std::make_unique<MainWindow>();
    window_->show();
    w().workbench()->documents()->openSession(file_path);
    waitIdle(w());
    QVERIFY(session().calibration());
    QVERIFY((session().calibration()->transform.translation - computed.transform.translation).norm() < 1e-9);
  }
};

SEAMLINE_GUI_TEST_MAIN(CalibrationDialogTest)
#include "test_calibration_dialog.moc"
