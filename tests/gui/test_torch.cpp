// The torch in the workbench (issue 24, items 2 and 7), driven through its
// widgets: the clearance scene (the simulator's tjointwall: a wall 30 mm beside
// a T joint's fillet) opened and detected; Check clearance flags the fillet
// beside the wall in the lines table and the view (the engine's test has the
// free fillet: tests/poses/test_torch_clearance.cpp); the
// suggestion applied is one undo step that clears it; the slider puts the torch
// at each pose, and its text gives the pose in the robot frame once a
// calibration is applied. File > Export report writes every kept seam with
// its clearance, as HTML and as PDF, and an old report survives a failed write.
#include <QAction>
#include <QApplication>
#include <QColor>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QTest>
#include <QUndoStack>

#include <memory>

#include "app/commands/set_calibration_command.h"
#include "app/jobs/job_gate.h"
#include "app/panels/lines_model.h"
#include "app/panels/lines_panel.h"
#include "app/panels/torch_box.h"
#include "app/tools/report_tool.h"
#include "app/tools/torch_tool.h"
#include "app/view/torch_actor.h"
#include "app/workbench.h"
#include "core/cloud_io.h"
#include "gui/gui_support.h"
#include "sim/simulator.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::answerNextFileDialog;
using seamline::testing::answerNextMessageBox;
using seamline::testing::tempPath;
using seamline::testing::waitIdle;

class TorchTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }
  TorchTool& tool() { return *w().tool<TorchTool>(); }

  // The simulated scene written, opened and detected as an operator does.
  sim::SimOutput openScene(const std::string& scene) {
    sim::SimOutput out = sim::simulate(scene, SimParams{});
    const QString path = tempPath(QString::fromStdString(scene) + ".pcd");
    saveCloudPcd(out.cloud, path.toStdString());
    if (session().isModified() && session().hasCloud()) answerNextMessageBox("unsavedBox", QMessageBox::Discard);
    answerNextFileDialog(path);
    w().action("actionOpenCloud")->trigger();
    waitIdle(w());
    w().action("actionDetect")->trigger();
    waitIdle(w());
    return out;
  }

  // The detected line within 10 mm and 5 deg of a true edge; -1 if none.
  int lineNear(const sim::TruthEdge& e) {
    const Eigen::Vector3d mid = (e.p0 + e.p1) / 2, dir = (e.p1 - e.p0).normalized();
    for (const auto& l : session().lines().lines()) {
      const Eigen::Vector3d d = (l.p1 - l.p0).normalized();
      const Eigen::Vector3d off = (l.p0 + l.p1) / 2 - mid;
      if ((off - off.dot(dir) * dir).norm() < 0.01 && std::abs(d.dot(dir)) > std::cos(5 * M_PI / 180)) return l.uid;
    }
    return -1;
  }

  bool checked(int uid) {
    const SeamTorch* s = tool().check().find(uid);
    return s && s->checked;
  }

  QModelIndex clearanceCell(int uid) {
    LinesModel* m = w().linesPanel()->model();
    return m->index(m->rowOf(uid), LinesModel::Clearance);
  }

 private slots:
  void init() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
    QVERIFY(!tool().actor()->torchShown());  // put away until the panel is shown
    tool().activate();
    QApplication::processEvents();
  }
  void cleanup() { seamline::testing::closeMainWindow(window_); }

  void wallBesideTheFilletIsFlaggedAndTheSuggestionClearsIt() {
    const sim::SimOutput out = openScene("tjointwall");
    QVERIFY2(session().result(), qPrintable(w().lastError()));
    // The sensor looks along the gap from the wall's side: it sees the web's
    // fillet beside the wall (truth edge 1), not the one behind the web.
    const int beside = lineNear(out.truth.edges[1]);
    QVERIFY2(beside >= 0, "the web's fillet beside the wall is detected");
    session().setSelection({beside});
    QTest::mouseClick(tool().box()->checkButton(), Qt::LeftButton);
    waitIdle(w());
    const SeamTorch* s = tool().check().find(beside);
    QVERIFY(s && s->checked);
    qInfo("beside the wall: %s; %s", qPrintable(clearanceSummary(*s, tool().check().clearance)),
          qPrintable(suggestionText(*s)));
    QVERIFY2(s->clearance.flagged.size() >= 20, qPrintable(tool().box()->summary()));
    QVERIFY(s->clearance.suggested);
    // The table and the view say so.
    QVERIFY2(clearanceCell(beside).data().toString().contains("poses nearer than 5.0 mm"),
             qPrintable(clearanceCell(beside).data().toString()));
    QCOMPARE(clearanceCell(beside).data(Qt::BackgroundRole).value<QColor>(), QColor(255, 205, 205));
    QCOMPARE(tool().actor()->flaggedAxes(), int(s->clearance.flagged.size()));
    QVERIFY(tool().box()->summary().contains("Clears at work"));
    // Applied: one undo step, and the check runs again by itself.
    const double work = s->clearance.work_angle_deg, travel = s->clearance.travel_angle_deg;
    QVERIFY(tool().box()->applyButton()->isEnabled());
    const int steps = session().undoStack()->count();
    QTest::mouseClick(tool().box()->applyButton(), Qt::LeftButton);
    QCOMPARE(session().undoStack()->count(), steps + 1);
    QCOMPARE(session().weld().forSeam(beside).pose.work_angle_deg, work);
    QCOMPARE(session().weld().forSeam(beside).pose.travel_angle_deg, travel);
    QVERIFY(QTest::qWaitFor([&] { return checked(beside); }, 30000));
    waitIdle(w());
    QVERIFY2(tool().check().find(beside)->clearance.flagged.empty(), qPrintable(tool().box()->summary()));
    QCOMPARE(tool().actor()->flaggedAxes(), 0);
    QVERIFY(!clearanceCell(beside).data(Qt::BackgroundRole).isValid());
    // Undone: the bisector again, flagged again; redone: clear.
    session().undoStack()->undo();
    QVERIFY(!session().weld().hasOwn(beside));
    QVERIFY(QTest::qWaitFor([&] { return checked(beside); }, 30000));
    waitIdle(w());
    QVERIFY(tool().check().find(beside)->clearance.flagged.size() >= 20);
    session().undoStack()->redo();
    QVERIFY(QTest::qWaitFor([&] { return checked(beside); }, 30000));
    waitIdle(w());
    QVERIFY(tool().check().find(beside)->clearance.flagged.empty());
  }

  void sliderPutsTheTorchAtEachPose() {
    openScene("tjoint");
    const SeamTorch* s = tool().check().find(tool().shownSeam());
    QVERIFY(s && s->poses.size() > 3);
    QSlider* slider = tool().box()->slider();
    QCOMPARE(slider->maximum(), int(s->poses.size()) - 1);
    for (int k : {0, 3, slider->maximum()}) {
      slider->setValue(k);
      const Eigen::Matrix4d m = tool().actor()->torchPlacement();
      QVERIFY(tool().actor()->torchShown());
      QVERIFY((m.block<3, 1>(0, 3) - s->poses[std::size_t(k)].position).norm() < 1e-12);
      QVERIFY((m.block<3, 3>(0, 0) - s->poses[std::size_t(k)].frame()).norm() < 1e-12);
    }
    QVERIFY2(tool().box()->poseText().startsWith(QString("Pose %1 of %1 (retreat)").arg(s->poses.size())),
             qPrintable(tool().box()->poseText()));
    QVERIFY(tool().box()->poseText().contains("sensor frame"));
    // With a calibration: the pose in the robot frame (a shift of 1 m in x).
    calib::CalibrationFile c;
    c.transform.translation = Eigen::Vector3d(1, 0, 0);
    session().undoStack()->push(new SetCalibrationCommand(&session(), c, "shift.yaml", "calibration"));
    slider->setValue(0);
    const Eigen::Vector3d p = (s->poses[0].position + Eigen::Vector3d(1, 0, 0)) * 1000;
    QVERIFY2(tool().box()->poseText().contains(QString("%1, %2, %3 mm in the robot frame")
                                                   .arg(p.x(), 0, 'f', 1)
                                                   .arg(p.y(), 0, 'f', 1)
                                                   .arg(p.z(), 0, 'f', 1)),
             qPrintable(tool().box()->poseText()));
  }

  // Detect while a check runs (it starts by itself after a change): the check
  // gives way, the detection runs and is not refused as "busy".
  void detectionIsNotRefusedByACheck() {
    openScene("tjoint");
    const int steps = session().undoStack()->count();
    QVERIFY(tool().checkClearance());
    QCOMPARE(w().workbench()->jobs()->kind(), JobKind::Clearance);
    w().action("actionDetect")->trigger();
    // The detection starts once the check has given way, then lands as an undo step.
    QVERIFY(QTest::qWaitFor([&] { return session().undoStack()->count() == steps + 1; }, 30000));
    waitIdle(w());
    QVERIFY2(w().lastError().isEmpty(), qPrintable(w().lastError()));
    QVERIFY(QTest::qWaitFor([&] { return tool().check().checked(); }, 30000));  // and the check ran again
  }

  void reportHasEveryKeptSeam() {
    openScene("tjointwall");
    QTest::mouseClick(tool().box()->checkButton(), Qt::LeftButton);
    waitIdle(w());
    QVERIFY(tool().check().checked());
    const QString html = tempPath("part.html"), pdf = tempPath("part.pdf");
    answerNextFileDialog(html);
    w().action("actionExportReport")->trigger();
    QVERIFY2(QFile::exists(html), qPrintable(w().lastError()));
    QVERIFY(w().tool<ReportTool>()->exportReport(pdf));
    QFile h(html);
    QVERIFY(h.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(h.readAll());
    int kept = 0;
    for (const auto& l : session().lines().lines()) {
      const QString row = QString("<tr><td>%1</td>").arg(QString::fromStdString(edit::lineLabel(l.uid)));
      QCOMPARE(text.contains(row), l.kept);
      kept += l.kept;
      const SeamTorch* t = tool().check().find(l.uid);
      if (l.kept && t) QVERIFY(text.contains(clearanceSummary(*t, tool().check().clearance).toHtmlEscaped()));
    }
    QVERIFY(kept >= 1 && kept < int(session().lines().size()));  // the convex edge is not kept
    QVERIFY(text.contains(QString("Kept: %1 of the").arg(kept)));
    QVERIFY(text.contains("<img src='data:image/png;base64,"));
    QVERIFY(text.contains("None applied: the seams are in the sensor frame"));
    QFile p(pdf);
    QVERIFY(p.open(QIODevice::ReadOnly));
    const QByteArray bytes = p.readAll();
    QVERIFY(bytes.startsWith("%PDF-"));
    QVERIFY2(bytes.size() > 20000, qPrintable(QString::number(bytes.size())));  // with the picture
    // A write that fails keeps the old report.
    QVERIFY(!w().tool<ReportTool>()->exportReport(tempPath("no-such-folder/part.pdf")));
    QVERIFY(w().lastError().contains("Cannot export the report"));
    QVERIFY(QFile(html).size() > 0);
  }
};

SEAMLINE_GUI_TEST_MAIN(TorchTest)
#include "test_torch.moc"
