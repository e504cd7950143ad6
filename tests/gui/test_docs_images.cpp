// The user guide's editing screenshots, made by driving the real window: a
// selected line with its handles and ring and the inspector, a drag in progress,
// the pass-through box. The states are checked every run; the images are
// written to docs/images only with SEAMLINE_DOCS_IMAGES=1.
#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTest>
#include <QTextDocument>

#include "app/capture_feed.h"
#include "app/dialogs/calibration_dialog.h"
#include "app/dialogs/capture_dialog.h"
#include "app/dialogs/hand_eye_dialog.h"
#include "app/dialogs/program_export_dialog.h"
#include "app/panels/colour_panel.h"
#include "app/panels/inspector_panel.h"
#include "app/panels/passthrough_panel.h"
#include "app/panels/torch_box.h"
#include "app/part_report.h"
#include "app/tools/hand_eye_tool.h"
#include "app/tools/poses_tool.h"
#include "app/tools/torch_tool.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "calib/hand_eye_case.h"
#include "calib/hand_eye_io.h"
#include "calib/horn.h"
#include "core/cloud_io.h"
#include "edit/line_ops.h"
#include "gui/gui_support.h"
#include "sim/simulator.h"
#include "sim/virtual_robot.h"
#include "ui_calibration_dialog.h"
#include "ui_capture_dialog.h"
#include "ui_colour_panel.h"
#include "ui_inspector_panel.h"
#include "ui_passthrough_panel.h"

using namespace seamline;
using namespace seamline::app;

class DocsImagesTest : public QObject {
  Q_OBJECT

  void shoot(MainWindow& w, const QString& name) {
    w.view()->renderFull();
    const QImage image = w.grab().toImage();
    QVERIFY(!image.isNull());
    if (qEnvironmentVariableIsSet("SEAMLINE_DOCS_IMAGES"))
      QVERIFY(image.save(QDir(SEAMLINE_SOURCE_DIR).filePath("docs/images/" + name + ".png")));
  }

  // The window at the pictures' size with `cloud` opened and detected.
  void openDetected(MainWindow& w, const QString& cloud) {
    w.resize(1500, 920);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.workbench()->documents()->openClouds({cloud});
    testing::waitIdle(w);
    w.workbench()->detection()->detect();
    testing::waitIdle(w);
    QVERIFY(w.workbench()->session()->result());
  }

 private slots:
  void editingScreenshots() {
    MainWindow w;
    openDetected(w, testing::sourcePath("data/samples/corner_kinect.pcd"));
    if (QTest::currentTestFailed()) return;
    Workbench* wb = w.workbench();
    Session* s = wb->session();
    w.view()->applyPreset(ViewPreset::Sensor);
    w.view()->renderFull();

    // A seam selected by a click: end handles, the ring, the inspector.
    const edit::EditableLine line = s->lines().lines()[0];
    QTest::mouseClick(w.view()->vtkWidget(), Qt::LeftButton, {},
                      w.view()->screenPosition(line.p0 + (line.p1 - line.p0) / 3.0));
    QApplication::processEvents();
    QCOMPARE(s->selection(), std::vector<int>{line.uid});
    QVERIFY(w.inspector()->ui()->moveBox->isEnabled());
    shoot(w, "edit-selected");

    // The same seam moved 15 mm up its plane, then its length set: the History lists both.
    wb->edits()->apply(
        [&](const edit::LineSet& l) { return edit::translateAlong(l, line.uid, edit::Axis::Normal1, 0.015); });
    wb->edits()->apply([&](const edit::LineSet& l) { return edit::setLength(l, line.uid, 0.2, edit::Anchor::Middle); });
    QCOMPARE(s->undoStack()->count(), 3);  // the detection, the move, the length
    shoot(w, "edit-moved");
    s->undoStack()->undo();
    s->undoStack()->undo();

    // The pass-through box: the far side of the table outside, greyed.
    w.findChild<QAction*>("actionPassThroughBox")->trigger();
    QApplication::processEvents();
    Ui::PassThroughPanel& box = *w.passThroughPanel()->ui();
    const Eigen::AlignedBox3d cloud = w.view()->cloudBounds();
    box.zMax->setValue((cloud.min().z() + 0.65 * cloud.sizes().z()));
    QApplication::processEvents();
    QVERIFY(box.kept->text().startsWith("Kept: "));
    shoot(w, "edit-passthrough");
    s->markSaved();
  }

  // A pipe on a plate: its fillet (a circle) selected in the lines table, white
  // in the view, the inspector's Selected paths box.
  void curveScreenshot() {
    MainWindow w;
    SimParams params;
    params.distance = 0.6;
    const sim::SimOutput out = sim::simulate("pipe", params);
    const QString path = testing::tempPath("pipe.pcd");
    saveCloudPcd(out.cloud, path.toStdString());
    openDetected(w, path);
    if (QTest::currentTestFailed()) return;
    Workbench* wb = w.workbench();
    Session* s = wb->session();
    int fillet = -1;
    for (const auto& p : s->paths())
      if (p.kind == "circle" && p.kept) fillet = p.id;
    QVERIFY(fillet >= 0);
    s->setPathSelection({fillet});
    QApplication::processEvents();
    QVERIFY(w.findChild<QWidget*>("pathBox")->isVisible());
    w.view()->applyPreset(ViewPreset::Sensor);
    // Closer: the pipe fills the view's middle, seen from the sensor.
    CameraState camera = w.view()->cameraState();
    const Eigen::Vector3d at = out.truth.curves.front().center;
    const Eigen::Vector3d eye = Eigen::Vector3d::Zero();
    const Eigen::Vector3d near = at + 0.75 * (eye - at);
    camera.focal_point = {at.x(), at.y(), at.z()};
    camera.position = {near.x(), near.y(), near.z()};
    w.view()->setCameraState(camera);
    shoot(w, "curve-seam");
    s->markSaved();
  }

  // The Poses panel on the inside-corner sample and File > Export robot program's dialog.
  void posesScreenshots() {
    MainWindow w;
    openDetected(w, testing::sourcePath("data/samples/corner_kinect.pcd"));
    if (QTest::currentTestFailed()) return;
    Workbench* wb = w.workbench();
    Session* s = wb->session();
    s->setSelection({s->lines().lines().front().uid});
    PosesTool& poses = *w.tool<PosesTool>();
    poses.activate();
    // The Poses panel tall enough for all its groups, as a user drags the dock's edge.
    QDockWidget* dock = w.findChild<QDockWidget*>("posesDock");
    QVERIFY(dock);
    w.resizeDocks({dock}, {640}, Qt::Vertical);
    QApplication::processEvents();
    w.view()->applyPreset(ViewPreset::Sensor);
    shoot(w, "poses-panel");
    w.findChild<QAction*>("actionExportProgram")->trigger();
    QApplication::processEvents();
    ProgramExportDialog* dialog = poses.exportDialog();
    QVERIFY(dialog && dialog->isVisible());
    // A plain path in the picture, not the test's temporary folder.
    dialog->findChild<QLineEdit*>("path")->setText("/home/welder/parts/corner.mod");
    QApplication::processEvents();
    const QImage image = dialog->grab().toImage();
    QVERIFY(!image.isNull());
    if (qEnvironmentVariableIsSet("SEAMLINE_DOCS_IMAGES"))
      QVERIFY(image.save(QDir(SEAMLINE_SOURCE_DIR).filePath("docs/images/program-export.png")));
    dialog->reject();
    s->markSaved();
  }

  // The torch panel on the clearance scene: the fillet beside the wall checked,
  // its flagged poses red, the torch at the middle of the seam.
  void torchScreenshot() {
    MainWindow w;
    const sim::SimOutput out = sim::simulate("tjointwall", SimParams{});
    const QString path = testing::tempPath("tjointwall.pcd");
    saveCloudPcd(out.cloud, path.toStdString());
    openDetected(w, path);
    if (QTest::currentTestFailed()) return;
    Workbench* wb = w.workbench();
    Session* s = wb->session();
    QVERIFY(s->result());
    const sim::TruthEdge& e = out.truth.edges[1];  // the web's fillet beside the wall
    int beside = -1;
    for (const auto& l : s->lines().lines())
      if (((l.p0 + l.p1) / 2 - (e.p0 + e.p1) / 2).norm() < 0.03) beside = l.uid;
    QVERIFY(beside >= 0);
    s->setSelection({beside});
    TorchTool& torch = *w.tool<TorchTool>();
    torch.activate();
    QVERIFY(torch.checkClearance());
    testing::waitIdle(w);
    QVERIFY(torch.check().checked());
    torch.box()->slider()->setValue(torch.box()->slider()->maximum() / 2);
    w.view()->applyPreset(ViewPreset::Sensor);
    shoot(w, "torch-clearance");
    // The part report as File > Export report lays it out (its PDF's pages are this document).
    ReportInput report;
    report.session = s;
    report.torch = &torch.check();
    report.view = w.view()->grabView();
    report.created = "2026-12-17T12:00:00";
    QTextDocument doc;
    doc.addResource(QTextDocument::ImageResource, QUrl("view.png"), report.view);
    doc.setHtml(reportHtml(report, "view.png"));
    doc.setTextWidth(900);
    QImage page(900, int(doc.size().height()), QImage::Format_RGB32);
    page.fill(Qt::white);
    QPainter painter(&page);
    doc.drawContents(&painter);
    painter.end();
    QVERIFY(page.height() > 400);
    if (qEnvironmentVariableIsSet("SEAMLINE_DOCS_IMAGES"))
      QVERIFY(page.save(QDir(SEAMLINE_SOURCE_DIR).filePath("docs/images/part-report.png")));
    s->markSaved();
  }

  // The colour tool on the marked D435 sample: the green preset's mask, then the path.
  void colourToolScreenshots() {
    MainWindow w;
    w.resize(1500, 920);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.workbench()->documents()->openClouds({testing::sourcePath("data/samples/usweep_d435.pcd")});
    testing::waitIdle(w);
    w.findChild<QAction*>("actionColourSeam")->setChecked(true);
    w.colourPanel()->ui()->presetGreen->click();
    QApplication::processEvents();
    QVERIFY(w.colourPanel()->ui()->markedCount->text().contains("of 76800"));
    shoot(w, "colour-mask");
    w.colourPanel()->ui()->extract->click();
    testing::waitIdle(w);
    QVERIFY(!w.workbench()->session()->paths().empty());
    shoot(w, "colour-path");
    w.workbench()->session()->markSaved();
  }

  // The calibration dialog with a computed result (pairs of a known transform, 0.3 mm noise).
  void calibrationScreenshot() {
    MainWindow w;
    w.resize(1500, 920);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    std::vector<calib::PointPair> pairs;
    const double noise[][3] = {{0.2, -0.1, 0.3},  {-0.3, 0.2, 0.1}, {0.1, 0.3, -0.2},
                               {-0.2, -0.3, 0.2}, {0.3, 0.1, -0.1}, {-0.1, 0.2, 0.3}};
    const double at[][3] = {{-0.2, -0.15, 0.7}, {0.2, -0.15, 0.72}, {0.2, 0.15, 0.8},
                            {-0.2, 0.15, 0.78}, {0.0, 0.0, 0.9},    {0.1, -0.05, 0.65}};
    for (int i = 0; i < 6; ++i) {
      calib::PointPair p;
      p.sensor = {at[i][0], at[i][1], at[i][2]};
      p.robot = Eigen::Vector3d(0.9 - p.sensor.z(), p.sensor.x(), 0.5 - p.sensor.y()) +
                1e-3 * Eigen::Vector3d(noise[i][0], noise[i][1], noise[i][2]);
      pairs.push_back(p);
    }
    pairs[4].robot.y() += 0.02;  // a mismeasured pair, flagged
    w.findChild<QAction*>("actionCalibration")->trigger();
    CalibrationDialog* d = w.calibrationDialog();
    d->setPairs(pairs);
    QSignalSpy done(d, &CalibrationDialog::computed);
    d->ui()->compute->click();
    QVERIFY(done.wait(30000));
    QVERIFY(done.front().front().toBool());
    d->resize(980, 720);
    QApplication::processEvents();
    const QImage image = d->grab().toImage();
    QVERIFY(!image.isNull());
    if (qEnvironmentVariableIsSet("SEAMLINE_DOCS_IMAGES"))
      QVERIFY(image.save(QDir(SEAMLINE_SOURCE_DIR).filePath("docs/images/calibration-dialog.png")));
  }

  // Tools > Hand-eye calibration: the virtual robot's 15 pose pairs, one robot
  // reading 6 mm off (flagged), computed.
  void handEyeScreenshot() {
    MainWindow w;
    w.resize(1500, 920);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const sim::SimulatedPairs d = sim::simulatePosePairs(sim::makeVirtualRobot(), sim::PosePairSim{});
    std::vector<calib::PosePair> pairs = seamline::testing::posePairsOf(d);
    pairs[4].flange.translation().x() += 0.006;
    w.findChild<QAction*>("actionHandEye")->trigger();
    HandEyeDialog* he = w.tool<HandEyeTool>()->dialog();
    he->setPairs(pairs);
    QSignalSpy done(he, &HandEyeDialog::computed);
    he->findChild<QPushButton*>("compute")->click();
    QVERIFY(done.wait(30000));
    QVERIFY(done.front().front().toBool());
    he->resize(1200, 860);
    QApplication::processEvents();
    const QImage image = he->grab().toImage();
    QVERIFY(!image.isNull());
    if (qEnvironmentVariableIsSet("SEAMLINE_DOCS_IMAGES"))
      QVERIFY(image.save(QDir(SEAMLINE_SOURCE_DIR).filePath("docs/images/hand-eye-dialog.png")));
  }

  // File > Capture with the simulated Kinect on the T joint: the preview
  // running after a 5-frame grab went into the session.
  void captureScreenshot() {
    MainWindow w;
    w.resize(1500, 920);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.findChild<QAction*>("actionCapture")->trigger();
    auto* dialog = w.findChild<CaptureDialog*>();
    QVERIFY(dialog);
    QVERIFY(QTest::qWaitForWindowExposed(dialog));
    dialog->resize(1180, 760);
    Ui::CaptureDialog& ui = *dialog->ui();
    ui.captureFolder->setText(testing::tempPath("captures"));
    dialog->setBackend("sim");
    dialog->setDevice("tjoint");
    QTest::qWait(600);
    QCOMPARE(ui.resolution->currentText(), QString("640x480 at 30 fps"));
    QTest::mouseClick(ui.startButton, Qt::LeftButton);
    QVERIFY(dialog->feed());
    QVERIFY(QTest::qWaitFor([&] { return dialog->previewRate() > 0; }, 30000));
    QSignalSpy done(dialog, &CaptureDialog::grabFinished);
    QTest::mouseClick(ui.grabButton, Qt::LeftButton);
    QVERIFY(done.wait(60000));
    testing::waitIdle(w);
    QVERIFY(done.front().at(0).toBool());
    QVERIFY(w.workbench()->session()->hasCloud());
    QTest::qWait(2500);  // two rate updates after the grab: the steady rate
    // The path of the grabbed file is the test's temporary folder: a plain one in the picture.
    const QString shown = dialog->message();
    QVERIFY(shown.contains("opened in the session"));
    ui.grabButton->setFocus();
    ui.captureFolder->setText("/home/operator/Documents/Seamline captures");
    ui.message->setText(
        shown.left(shown.indexOf(", saved as ")) +
        ", saved as /home/operator/Documents/Seamline captures/sim-tjoint-20261214-221500.pcd, and opened "
        "in the session.");
    ui.recordFolder->setText("/home/operator/Documents/Seamline captures/recording-20261214-221500");
    ui.captureFolder->setCursorPosition(0);
    ui.recordFolder->setCursorPosition(0);
    QApplication::processEvents();
    QVERIFY(ui.rate->text().startsWith("Preview "));
    const QImage image = dialog->grab().toImage();
    QVERIFY(!image.isNull());
    if (qEnvironmentVariableIsSet("SEAMLINE_DOCS_IMAGES"))
      QVERIFY(image.save(QDir(SEAMLINE_SOURCE_DIR).filePath("docs/images/capture-dialog.png")));
    else
      QVERIFY(image.save(testing::tempPath("capture-dialog.png")));
    w.workbench()->session()->markSaved();
  }
};

SEAMLINE_GUI_TEST_MAIN(DocsImagesTest)
#include "test_docs_images.moc"
