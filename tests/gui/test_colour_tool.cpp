// The colour seam tool through the real widgets (QtTest, under xvfb-run): the
// thesis' green ranges set with the sliders on the marked D435 sample, the live
// mask against the engine's, Extract and the path against the simulator's true
// marker centreline, "pick colour" in the view and in the image, the path's
// tools (undoable) and its export read back, a hue range wrapping around red.
#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTest>

#include <cmath>
#include <memory>

#include "app/dialogs/path_export_dialog.h"
#include "app/panels/colour_panel.h"
#include "app/panels/log_panel.h"
#include "app/panels/range_slider.h"
#include "app/tools/colour_seam_tool.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "core/cloud_io.h"
#include "core/config_params.h"
#include "gui/gui_support.h"
#include "seam/color_mask.h"
#include "seam/path_file.h"
#include "sim/simulator.h"
#include "support/seam_match.h"
#include "ui_colour_panel.h"
#include "ui_main_window.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::distanceToPolyline;
using seamline::testing::sourcePath;
using seamline::testing::tempPath;
using seamline::testing::waitIdle;

class ColourToolTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }
  ColourPanel& panel() { return *w().colourPanel(); }

  void openMarkedSample() {
    w().workbench()->documents()->openClouds({sourcePath("data/samples/usweep_d435.pcd")});
    waitIdle(w());
    QVERIFY2(session().hasCloud(), qPrintable(w().lastError()));
    w().action("actionColourSeam")->setChecked(true);
    QApplication::processEvents();
    QVERIFY(w().findChild<QDockWidget*>("colourDock")->isVisible());
  }

  // A handle dragged with the mouse to near `value`, then the arrow keys to it
  // exactly (how an operator fine-tunes a narrow groove).
  static void dragHandle(RangeSlider* s, bool low, int value) {
    const int from = s->positionOf(low ? s->low() : s->high());
    const int y = s->height() / 2 + 6;
    QTest::mousePress(s, Qt::LeftButton, Qt::NoModifier, QPoint(from, y));
    QVERIFY(s->dragging());
    QMouseEvent move(QEvent::MouseMove, QPoint(s->positionOf(value), y), Qt::LeftButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(s, &move);
    QTest::mouseRelease(s, Qt::LeftButton, Qt::NoModifier, QPoint(s->positionOf(value), y));
    for (int guard = 0; guard < 200 && (low ? s->low() : s->high()) != value; ++guard)
      QTest::keyClick(s, (low ? s->low() : s->high()) < value ? Qt::Key_Right : Qt::Key_Left);
    QCOMPARE(low ? s->low() : s->high(), value);
  }

  void setGreenWithTheSliders() {
    RangeSlider* hue = panel().slider(Channel::Hue);
    dragHandle(hue, true, 30);
    if (QTest::currentTestFailed()) return;
    dragHandle(hue, false, 50);
    if (QTest::currentTestFailed()) return;
    // Saturation typed into its spin box.
    panel().minBox(Channel::Sat)->setValue(80);
    QCOMPARE(panel().slider(Channel::Sat)->low(), 80);
    QCOMPARE(panel().slider(Channel::Sat)->high(), 255);
  }

  void extract() {
    panel().ui()->extract->click();
    waitIdle(w());
    QVERIFY2(!session().paths().empty(), qPrintable(w().lastError()));
  }

  // RMS distance of the path's samples to the true marker centreline, mm.
  double rmseToTruthMm(const std::vector<OrientedPoint>& path) {
    const sim::Truth truth = sim::readTruthFile(sourcePath("data/samples/usweep_d435.truth").toStdString());
    if (truth.paths.empty()) return 1e9;
    double sum = 0;
    for (const auto& p : path) {
      const double d = seamline::testing::distanceToPolyline(p.position, truth.paths.front());
      sum += d * d;
    }
    return std::sqrt(sum / double(path.size())) * 1000;
  }

 private slots:
  void init() {
    window_ = std::make_unique<MainWindow>();
    window_->resize(1500, 950);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanup() {
    session().markSaved();
    window_.reset();
  }

  void greenRangesThroughTheSlidersExtractThePath() {
    openMarkedSample();
    setGreenWithTheSliders();
    if (QTest::currentTestFailed()) return;
    const SeamParams p = panel().params();
    QCOMPARE(p.hue.min, 30);
    QCOMPARE(p.hue.max, 50);
    QCOMPARE(p.sat.min, 80);
    // The live mask is the engine's mask of those ranges, point for point.
    const std::vector<std::uint8_t> engine = seam::colourMask(*session().cloud(), p);
    QVERIFY(w().colourTool()->mask() == engine);
    std::size_t marked = 0;
    for (auto m : engine) marked += m;
    QVERIFY2(marked > 500, qPrintable(QString::number(marked)));
    QVERIFY(panel().ui()->markedCount->text().startsWith(QString::number(marked)));
    // An organized capture: its 2D image with the mask is shown.
    QVERIFY(panel().ui()->image->isVisible());
    extract();
    if (QTest::currentTestFailed()) return;
    const std::vector<OrientedPoint> path = session().paths().front().points;
    QVERIFY(path.size() >= 50);
    const double rmse = rmseToTruthMm(path);
    qInfo("path: %zu samples, %.3f mm rms from the true centreline", path.size(), rmse);
    QVERIFY2(rmse < 0.5, qPrintable(QString("%1 mm").arg(rmse)));
    // Tangents and normals: unit and orthogonal; the normal faces the sensor.
    for (const auto& q : path) {
      QVERIFY(std::abs(q.tangent.norm() - 1) < 1e-6);
      QVERIFY(std::abs(q.normal.norm() - 1) < 1e-6);
      QVERIFY(std::abs(q.tangent.dot(q.normal)) < 1e-3);
      QVERIFY(q.normal.dot(Eigen::Vector3d(session().cloud()->sensor_origin.cast<double>()) - q.position) > 0);
    }
    QVERIFY(w().view()->pathGlyphCount() >= 5);
    QVERIFY(w().logPanel()->text().contains("spline residual"));
    // One length: the panel's is extract-seam's on the same sample and ranges.
    Config config;
    config.seam = p;
    const QString yaml = seamline::testing::tempPath("seam.yaml"), json = seamline::testing::tempPath("seam.json");
    saveConfigFile(config, yaml.toStdString());
    QCOMPARE(QProcess::execute(QStringLiteral(SEAMLINE_BINARY_DIR "/bin/seamline-cli"),
                               {"extract-seam", sourcePath("data/samples/usweep_d435.pcd"), "--config", yaml, "-o",
                                seamline::testing::tempPath("seam.txt"), "--json", json}),
             0);
    QFile report(json);
    QVERIFY(report.open(QIODevice::ReadOnly));
    const double cliLength = QJsonDocument::fromJson(report.readAll())["spline"]["length"].toDouble();
    QVERIFY2(std::abs(cliLength - pathLength(path)) < 1e-9,
             qPrintable(QString("%1 vs %2").arg(cliLength).arg(pathLength(path))));
    QVERIFY2(panel().ui()->pathInfo->text().startsWith(QString::number(cliLength * 1000, 'f', 1) + " mm"),
             qPrintable(panel().ui()->pathInfo->text()));
    QCOMPARE(session().undoStack()->undoText(), QString("Extract the colour seam"));
    QCOMPARE(session().config().seam.hue.min, 30);
    session().undoStack()->undo();
    QVERIFY(session().paths().empty());
    session().undoStack()->redo();
    QCOMPARE(session().paths().front().points.size(), path.size());
  }

  void pickColourCentresTheRanges() {
    openMarkedSample();
    const sim::Truth truth = sim::readTruthFile(sourcePath("data/samples/usweep_d435.truth").toStdString());
    QVERIFY(!truth.paths.empty());
    QVERIFY(panel().params().hue.min == 160);  // the default red: no marker of it here
    const auto& centre = truth.paths.front()[truth.paths.front().size() / 3];
    w().view()->renderFull();
    panel().ui()->pickColour->click();
    QCOMPARE(w().view()->pickPurpose(), PickPurpose::Colour);
    QTest::mouseClick(w().view()->vtkWidget(), Qt::LeftButton, Qt::NoModifier, w().view()->screenPosition(centre));
    QApplication::processEvents();
    QCOMPARE(w().view()->pickPurpose(), PickPurpose::None);
    QVERIFY(!panel().ui()->pickColour->isChecked());
    const SeamParams p = panel().params();
    QVERIFY2(p.hue.min <= 40 && p.hue.max >= 40, qPrintable(QString("%1:%2").arg(p.hue.min).arg(p.hue.max)));
    std::size_t marked = 0;
    for (auto m : w().colourTool()->mask()) marked += m;
    QVERIFY2(marked > 500, qPrintable(QString::number(marked)));
    QVERIFY(w().logPanel()->text().contains("Picked colour"));
    // The same through the 2D image: back to red first, then a click on the marker's pixel.
    panel().applyPreset(MarkerPreset::Red);
    QCOMPARE(panel().params().hue.min, 160);
    const QPixmap shown = panel().ui()->image->pixmap(Qt::ReturnByValue);
    QVERIFY(!shown.isNull());
    // The marker's pixel: the cloud point nearest to the centreline point.
    const PointCloud& cloud = *session().cloud();
    std::size_t best = 0;
    double bestD = 1e9;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (!isFinite(cloud.points[i])) continue;
      const double d = (cloud.points[i].cast<double>() - centre).norm();
      if (d < bestD) bestD = d, best = i;
    }
    const int x = int(best % cloud.width), y = int(best / cloud.width);
    QLabel* image = panel().ui()->image;
    const double scale = double(shown.width()) / cloud.width;
    const QPoint at((image->width() - shown.width()) / 2 + int((x + 0.5) * scale),
                    (image->height() - shown.height()) / 2 + int((y + 0.5) * scale));
    QTest::mouseClick(image, Qt::LeftButton, Qt::NoModifier, at);
    QVERIFY2(panel().params().hue.min <= 40 && panel().params().hue.max >= 40,
             qPrintable(QString("%1:%2").arg(panel().params().hue.min).arg(panel().params().hue.max)));
  }

  void pathToolsAreUndoableAndExportReadsBack() {
    openMarkedSample();
    setGreenWithTheSliders();
    if (QTest::currentTestFailed()) return;
    extract();
    if (QTest::currentTestFailed()) return;
    const OrientedPath original = session().paths().front();
    const double length = pathLength(original.points);
    panel().ui()->trimLength->setValue(10);
    panel().ui()->trimStart->click();
    QVERIFY(std::abs(pathLength(session().paths().front().points) - (length - 0.010)) < 1e-4);
    QVERIFY((session().paths().front().points.back().position - original.points.back().position).norm() < 1e-12);
    panel().ui()->reverse->click();
    const OrientedPath reversed = session().paths().front();
    QVERIFY((reversed.points.front().position - original.points.back().position).norm() < 1e-12);
    QVERIFY((reversed.points.front().tangent + original.points.back().tangent).norm() < 1e-12);
    panel().ui()->deletePath->click();
    QVERIFY(session().paths().empty());
    QVERIFY(!panel().ui()->exportPath->isEnabled());
    QCOMPARE(session().undoStack()->undoText(), QString("Delete the path"));
    session().undoStack()->undo();
    session().undoStack()->undo();
    session().undoStack()->undo();
    QVERIFY(session().paths().front() == original);  // exact

    // Export through the dialog; the robot frame needs a calibration.
    const QString out = tempPath("path.txt");
    panel().ui()->exportPath->click();
    auto* dialog = w().findChild<PathExportDialog*>();
    QVERIFY(dialog && dialog->isVisible());
    QVERIFY(!dialog->findChild<QRadioButton*>("robotFrame")->isEnabled());
    dialog->findChild<QLineEdit*>("path")->setText(out);
    dialog->findChild<QDialogButtonBox*>("buttons")->button(QDialogButtonBox::Save)->click();
    QApplication::processEvents();
    const std::vector<OrientedPoint> back = seam::readPathFile(out.toStdString());
    QCOMPARE(back.size(), original.points.size());
    for (std::size_t i = 0; i < back.size(); ++i) {
      QVERIFY((back[i].position - original.points[i].position).norm() < 1e-6);  // 6 decimals: 1 um
      QVERIFY((back[i].normal - original.points[i].normal).norm() < 1e-5);
    }
    // The session file keeps the edited path.
    panel().ui()->reverse->click();
    const QString file = tempPath("colour.seamline");
    QVERIFY(w().workbench()->documents()->saveSession(file));
    session().markSaved();
    window_ = std::make_unique<MainWindow>();
    window_->show();
    w().workbench()->documents()->openSession(file);
    waitIdle(w());
    QCOMPARE(session().paths().size(), std::size_t(1));
    QVERIFY((session().paths().front().points.front().position - original.points.back().position).norm() < 1e-9);
  }

  // A hue range LO > HI takes the hues from LO up and from 0 to HI: on a
  // red-marked U (the simulator's red, hue about 178), 170:10 selects the marker
  // and nothing else, as the two plain ranges 170:180 and 0:10 together do.
  void hueRangeWrapsAroundRed() {
    SimParams sp;
    sp.sensor = SensorKind::D435;
    sp.distance = 0.3;
    sp.elevation_deg = 70;
    sp.marker = MarkerColour::Red;
    const auto sim = sim::simulate("usweep", sp);
    const QString red = tempPath("usweep-red.pcd");
    saveCloudPcd(sim.cloud, red.toStdString());
    w().workbench()->documents()->openClouds({red});
    waitIdle(w());
    QVERIFY2(session().hasCloud(), qPrintable(w().lastError()));
    w().action("actionColourSeam")->setChecked(true);
    QApplication::processEvents();
    panel().minBox(Channel::Hue)->setValue(170);
    panel().maxBox(Channel::Hue)->setValue(10);
    QVERIFY(panel().slider(Channel::Hue)->isWrapped());
    QVERIFY(panel().ui()->wrapNote->isVisible());
    const SeamParams p = panel().params();
    QCOMPARE(p.hue.min, 170);
    QCOMPARE(p.hue.max, 10);
    const auto& mask = w().colourTool()->mask();
    SeamParams upper = p, lower = p;
    upper.hue = {170, 180};
    lower.hue = {0, 10};
    const auto a = seam::colourMask(*session().cloud(), upper), b = seam::colourMask(*session().cloud(), lower);
    QCOMPARE(mask.size(), sim.cloud.size());
    std::size_t selected = 0, onMarker = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
      QCOMPARE(bool(mask[i]), bool(a[i] || b[i]));
      if (!mask[i]) continue;
      ++selected;
      onMarker += distanceToPolyline(session().cloud()->points[i].cast<double>(), sim.truth.paths[0]) < 0.004;
    }
    qInfo("170:10 selects %zu points, %zu within 4 mm of the marker's centreline", selected, onMarker);
    QVERIFY2(selected > 1000, qPrintable(QString::number(selected)));
    QVERIFY2(onMarker >= selected * 95 / 100, qPrintable(QString("%1 of %2").arg(onMarker).arg(selected)));
    // A non-wrapping channel swaps crossed limits instead.
    panel().minBox(Channel::Sat)->setValue(250);
    panel().maxBox(Channel::Sat)->setValue(20);
    QVERIFY(panel().params().sat.min <= panel().params().sat.max);
    panel().ui()->presetRed->click();
    QCOMPARE(panel().params().hue.min, 160);
    QCOMPARE(panel().params().hue.max, 180);
    QVERIFY(!panel().ui()->wrapNote->isVisible());
    // RGB mode: its own limits.
    panel().ui()->colourSpace->setCurrentIndex(1);
    QCOMPARE(panel().params().color_space, ColorSpace::Rgb);
    QVERIFY(w().colourTool()->mask() == seam::colourMask(*session().cloud(), panel().params()));
    // Closing the tool takes the mask off the view.
    w().action("actionColourSeam")->setChecked(false);
    QVERIFY(w().colourTool()->mask().empty());
  }
};

SEAMLINE_GUI_TEST_MAIN(ColourToolTest)
#include "test_colour_tool.moc"
