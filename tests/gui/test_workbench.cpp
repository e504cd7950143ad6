// The workbench driven through its real actions and widgets (QtTest, under
// xvfb-run): open, detect, cancel, bad files, export, sessions, the unsaved
// guard, the parameter re-run, and the selection between table and view.
#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFile>
#include <QItemSelectionModel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QRadioButton>
#include <QRegularExpression>
#include <QSettings>
#include <QTableView>
#include <QTest>

#include <cmath>
#include <fstream>
#include <memory>

#include "app/dialogs/export_dialog.h"
#include "app/jobs/detection_jobs.h"
#include "app/panels/lines_model.h"
#include "app/panels/lines_panel.h"
#include "app/panels/log_panel.h"
#include "app/panels/param_editor.h"
#include "app/panels/parameters_panel.h"
#include "app/panels/quantity_edit.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "core/cloud_io.h"
#include "core/lines_file.h"
#include "edges/edge_types.h"
#include "gui/gui_support.h"
#include "sim/simulator.h"
#include "ui_main_window.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::answerNextFileDialog;
using seamline::testing::answerNextMessageBox;
using seamline::testing::sourcePath;
using seamline::testing::tempPath;
using seamline::testing::waitIdle;

namespace {

const QString kTJoint = "data/samples/tjoint_kinect.pcd";
const QString kCorner = "data/samples/corner_kinect.pcd";

// Endpoints as the table shows them (mm text), back in metres.
Eigen::Vector3d parseMm(const QString& text) {
  const QStringList p = text.split(',');
  return Eigen::Vector3d(p[0].toDouble(), p[1].toDouble(), p[2].toDouble()) / 1000.0;
}

double distanceToLine(const Eigen::Vector3d& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = (b - a).normalized();
  const Eigen::Vector3d r = q - a;
  return (r - r.dot(d) * d).norm();
}

}  // namespace

class WorkbenchTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }

  void openThroughTheMenu(const QString& relative) {
    // Opening replaces the document: the guard asks first when it has changes.
    if (session().isModified() && session().hasCloud()) answerNextMessageBox("unsavedBox", QMessageBox::Discard);
    answerNextFileDialog(relative.startsWith('/') ? relative : sourcePath(relative));
    w().action("actionOpenCloud")->trigger();
    waitIdle(w());
    QVERIFY2(session().hasCloud(), qPrintable(w().lastError()));
  }

  void detect() {
    w().action("actionDetect")->trigger();
    waitIdle(w());
    QVERIFY2(session().result(), qPrintable(w().lastError()));
  }

 private slots:
  void init() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
  }

  void cleanup() { seamline::testing::closeMainWindow(window_); }

  // The sample through File > Open and Detect seams: the table shows its true seam.
  void openDetectAndCheckTheTableAgainstTheTruth() {
    openThroughTheMenu(kTJoint);
    detect();
    const sim::Truth truth = sim::readTruthFile(sourcePath("data/samples/tjoint_kinect.truth").toStdString());
    QTableView* table = w().linesPanel()->table();
    QVERIFY(table->model()->rowCount() >= 1);
    int matched = 0;
    for (const auto& edge : truth.edges) {
      if (!edge.seam || edge.visible_fraction < 0.5) continue;
      for (int row = 0; row < table->model()->rowCount(); ++row) {
        const Eigen::Vector3d p0 = parseMm(table->model()->index(row, LinesModel::Start).data().toString());
        const Eigen::Vector3d p1 = parseMm(table->model()->index(row, LinesModel::End).data().toString());
        const Eigen::Vector3d mid = 0.5 * (edge.p0 + edge.p1);
        if (distanceToLine(mid, p0, p1) > 0.001) continue;  // within 1 mm of the true seam
        const double e0 = std::min((p0 - edge.p0).norm(), (p0 - edge.p1).norm());
        const double e1 = std::min((p1 - edge.p0).norm(), (p1 - edge.p1).norm());
        QVERIFY2(e0 < 0.005 && e1 < 0.005, "endpoints within 5 mm of the truth");
        QCOMPARE(table->model()->index(row, LinesModel::Type).data().toString(), QString("concave"));
        ++matched;
      }
    }
    QCOMPARE(matched, 1);
    QVERIFY(w().logPanel()->text().contains("planes"));
    QVERIFY(w().windowTitle().contains("*"));  // a detection is an unsaved change
  }

  // The lines table, the result an operator looks for, is the tab in front of
  // its dock group at the first start (the Poses panel shares its place).
  void linesTableInFrontAtTheStart() {
    auto* lines = w().findChild<QDockWidget*>("linesDock");
    QVERIFY(lines);
    QVERIFY2(!lines->visibleRegion().isEmpty(), "the lines dock is hidden behind another tab");
  }

  // The welder's questions in the table: a butt joint with a 3 mm root gap is
  // listed as "butt" with its gap, within 0.5 mm of the simulator's truth.
  void tableShowsTheJointAndItsFitUp() {
    SimParams p;
    p.root_gap = 0.003;
    const sim::SimOutput out = sim::simulate("buttjoint", p);
    const QString path = tempPath("butt-gap-3mm.pcd");
    saveCloudPcd(out.cloud, path.toStdString());
    openThroughTheMenu(path);
    detect();
    QTableView* table = w().linesPanel()->table();
    int butts = 0;
    for (int row = 0; row < table->model()->rowCount(); ++row) {
      if (table->model()->index(row, LinesModel::Joint).data().toString() != "butt") continue;
      ++butts;
      const QString fitup = table->model()->index(row, LinesModel::FitUp).data().toString();
      const QRegularExpressionMatch gap = QRegularExpression("gap ([0-9.]+) mm").match(fitup);
      QVERIFY2(gap.hasMatch(), qPrintable(fitup));
      QVERIFY2(std::abs(gap.captured(1).toDouble() - 3.0) <= 0.5, qPrintable(fitup));
      QVERIFY(table->model()->index(row, LinesModel::Joint).data(Qt::ToolTipRole).toString().contains("confidence"));
    }
    QCOMPARE(butts, 1);
  }

  // Cancel mid-run: the earlier result, lines and undo history stay as they were.
  void cancelMidwayKeepsTheOldState() {
    openThroughTheMenu(kCorner);
    detect();
    // Let the first result's renders (the subset now, the whole cloud a moment
    // later) happen before the run: the cancel must reach the job while it runs.
    QTest::qWait(600);
    const auto before = session().result();
    const std::size_t lines = session().lines().size();
    const int steps = session().undoStack()->count();
    bool cancelled = false;
    auto connection =
        connect(w().workbench()->jobs(), &JobGate::progressChanged, this, [&](double, const QString& stage) {
          if (stage == "planes" && !cancelled) {
            cancelled = true;
            w().action("actionCancel")->trigger();
          }
        });
    JobOutcome outcome;
    auto finished = connect(w().workbench()->jobs(), &JobGate::finished, this,
                            [&](JobKind, const QString&, const JobOutcome& o) { outcome = o; });
    w().action("actionDetect")->trigger();
    waitIdle(w());
    disconnect(connection);
    disconnect(finished);
    QVERIFY(cancelled);
    QCOMPARE(int(outcome.status), int(JobOutcome::Status::Cancelled));
    QCOMPARE(session().result(), before);
    QCOMPARE(session().lines().size(), lines);
    QCOMPARE(session().undoStack()->count(), steps);
    QVERIFY(w().logPanel()->text().contains("cancelled"));
    QVERIFY(!w().statusText().isEmpty());
  }

  // A bad file: a message (without blocking the window), the session as it was.
  void badFileShowsTheMessageAndKeepsTheSession() {
    openThroughTheMenu(kTJoint);
    detect();
    const auto cloud = session().cloud();
    const auto result = session().result();
    const QString bad = tempPath("broken.pcd");
    {
      std::ofstream out(bad.toStdString());
      out << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100\nHEIGHT 1\nPOINTS 100\nDATA "
             "binary\nxx";
    }
    openThroughTheMenu(bad);
    QMessageBox* box = seamline::testing::visibleMessageBox("errorBox");
    QVERIFY(box);
    QVERIFY2(box->text().contains("broken.pcd"), qPrintable(box->text()));
    QVERIFY(!box->isModal() || box->windowModality() != Qt::ApplicationModal);
    box->close();
    QCOMPARE(session().cloud(), cloud);
    QCOMPARE(session().result(), result);
    QVERIFY(w().logPanel()->text().contains("Open failed"));
  }

  // Export through the dialog; the engine's reader gets the same lines back.
  void exportWritesWhatTheReaderReadsBack() {
    openThroughTheMenu(kCorner);
    detect();
    const QString out = tempPath("exported-lines.txt");
    w().action("actionExportLines")->trigger();
    auto* dialog = w().findChild<ExportDialog*>();
    QVERIFY(dialog && dialog->isVisible());
    dialog->findChild<QRadioButton*>("all")->setChecked(true);
    dialog->findChild<QLineEdit*>("path")->setText(out);
    dialog->findChild<QDialogButtonBox*>("buttons")->button(QDialogButtonBox::Save)->click();
    QApplication::processEvents();
    const LinesFile file = readLinesFile(out.toStdString());
    QCOMPARE(file.frame, std::string("sensor"));
    QCOMPARE(file.lines.size(), session().lines().size());
    for (std::size_t i = 0; i < file.lines.size(); ++i) {
      const auto& l = session().lines().lines()[i];
      QVERIFY((file.lines[i].p0 - l.p0).norm() < 1e-6);  // the file keeps 6 decimals (1 um)
      QVERIFY((file.lines[i].p1 - l.p1).norm() < 1e-6);
      QCOMPARE(file.lines[i].concave, l.concave);
    }
    // Only kept lines: a line dropped in the table is not written.
    const int dropped = session().lines().lines().front().uid;
    w().workbench()->edits()->setKept({dropped}, false);
    const QString kept = tempPath("kept-lines.txt");
    ExportRequest request{kept, edit::LineChoice::Kept, false};
    QVERIFY(w().workbench()->edits()->exportLines(request));
    int keptCount = 0;
    for (const auto& l : session().lines().lines()) keptCount += l.kept;
    QCOMPARE(readLinesFile(kept.toStdString()).lines.size(), std::size_t(keptCount));
    // The robot frame without a calibration is refused, and nothing is written.
    const QString robot = tempPath("robot-lines.txt");
    QVERIFY(!w().workbench()->edits()->exportLines({robot, edit::LineChoice::All, true}));
    QVERIFY(!QFile::exists(robot));
    if (auto* box = seamline::testing::visibleMessageBox("errorBox")) box->close();
  }

  // Save a session, open it in a fresh window: the same cloud, config, lines, kept flags, camera.
  void sessionSavedAndOpenedInAFreshWindow() {
    openThroughTheMenu(kCorner);
    // A changed parameter, a dropped line and a moved camera must all come back.
    ParamEditor* editor = w().parametersPanel()->editor("lines.min_length");
    QVERIFY(editor);
    editor->setValue(0.025);
    emit editor->edited();
    waitIdle(w());
    detect();
    const int dropped = session().lines().lines().back().uid;
    w().workbench()->edits()->setKept({dropped}, false);
    w().view()->applyPreset(ViewPreset::Top);
    const QString file = tempPath("corner.seamline");
    answerNextFileDialog(file);
    w().action("actionSaveSessionAs")->trigger();
    QVERIFY2(QFile::exists(file), qPrintable(w().lastError()));
    QVERIFY(!w().windowTitle().contains("*"));
    QVERIFY(w().windowTitle().contains("corner.seamline"));
    const CameraState camera = w().view()->cameraState();
    const edit::LineSet lines = session().lines();

    MainWindow fresh;
    fresh.show();
    QVERIFY(QTest::qWaitForWindowExposed(&fresh));
    answerNextFileDialog(file);
    fresh.action("actionOpenSession")->trigger();
    waitIdle(fresh);
    Session& s = *fresh.workbench()->session();
    QVERIFY2(s.result(), qPrintable(fresh.lastError()));
    QCOMPARE(s.config().edges.lines.min_length, 0.025);
    QCOMPARE(s.lines().size(), lines.size());
    for (std::size_t i = 0; i < lines.size(); ++i) {
      QVERIFY((s.lines().lines()[i].p0 - lines.lines()[i].p0).norm() < 1e-9);
      QCOMPARE(s.lines().lines()[i].kept, lines.lines()[i].kept);
    }
    const CameraState back = fresh.view()->cameraState();
    for (int k = 0; k < 3; ++k) QVERIFY(std::abs(back.position[k] - camera.position[k]) < 1e-9);
    QVERIFY(!fresh.windowTitle().contains("*"));
    QVERIFY(!s.isModified());
  }

  // Closing with unsaved changes asks; Cancel keeps the window, Discard closes it.
  void unsavedChangesAreGuarded() {
    openThroughTheMenu(kTJoint);
    detect();
    QVERIFY(session().isModified());
    QString question;
    answerNextMessageBox("unsavedBox", QMessageBox::Cancel, &question);
    QVERIFY(!w().close());
    QVERIFY(question.contains("unsaved"));
    QVERIFY(w().isVisible());
    answerNextMessageBox("unsavedBox", QMessageBox::Discard);
    QVERIFY(w().close());
  }

  // A parameter change re-runs from its stage after a pause, as one undo step.
  void parameterChangeRerunsFromItsStageAndUndoes() {
    openThroughTheMenu(kCorner);
    detect();
    const std::size_t before = session().lines().size();
    const auto resultBefore = session().result();
    double shortest = 1e9;
    for (const auto& l : session().lines().lines()) shortest = std::min(shortest, l.length());
    ParamEditor* editor = w().parametersPanel()->editor("lines.min_length");
    auto* spin = editor->findChild<QuantityEdit*>();
    QVERIFY(spin);
    spin->setValue(shortest + 0.002);  // what typing and Enter do
    waitIdle(w());
    QVERIFY(session().lines().size() < before);
    QVERIFY2(w().logPanel()->text().contains("re-ran from the lines stage"), qPrintable(w().logPanel()->text()));
    QVERIFY(w().workbench()->detection()->lastEngineMs() > 0);
    QCOMPARE(session().undoStack()->undoText(), QString("Change lines.min_length 0.02 -> %1")
                                                    .arg(QString::fromStdString(describeParamValue(spin->quantity()))));
    session().undoStack()->undo();
    QCOMPARE(session().result(), resultBefore);
    QCOMPARE(session().lines().size(), before);
    QCOMPARE(session().config().edges.lines.min_length, 0.02);
    QApplication::processEvents();
    QCOMPARE(spin->quantity(), 0.02);  // the panel follows the undo
    session().undoStack()->redo();
    QVERIFY(session().lines().size() < before);
  }

  // Memory short after a run: the data kept for fast re-runs goes, from this
  // result and the undo history's; the next change runs the whole detection,
  // and its lines keep their uids.
  void shortMemoryDropsTheRerunDataAndTheNextChangeRunsItAll() {
    openThroughTheMenu(kCorner);
    detect();
    const auto first = session().result();
    QVERIFY(first->rerun->grid);  // this machine has the memory
    // A planes-stage change first: the undo history then holds two grids.
    Config refit = session().config();
    refit.edges.planes.refine_iterations += 1;
    w().workbench()->detection()->applyConfigNow(refit);
    waitIdle(w());
    const auto second = session().result();
    QVERIFY(second != first && second->rerun != first->rerun && second->rerun->grid);
    const std::vector<edit::EditableLine> lines = session().lines().lines();
    double shortest = 1e9;
    for (const auto& l : lines) shortest = std::min(shortest, l.length());
    RerunMemory& memory = w().workbench()->detection()->rerunMemory();
    memory.setProbe([] { return std::optional<std::uint64_t>(std::uint64_t(1) << 20); });
    ParamEditor* editor = w().parametersPanel()->editor("lines.min_length");
    auto* spin = editor->findChild<QuantityEdit*>();
    spin->setValue(shortest + 0.002);
    waitIdle(w());
    QVERIFY(session().lines().size() < lines.size());
    QVERIFY2(w().logPanel()->text().contains("re-ran from the lines stage"), qPrintable(w().logPanel()->text()));
    QVERIFY2(w().logPanel()->text().contains("Memory is short (1 MiB available)"), qPrintable(w().logPanel()->text()));
    QVERIFY(!session().result()->rerun->grid);
    QVERIFY(!session().result()->rerun->kept);
    QVERIFY(!first->rerun->grid && !second->rerun->grid);  // the undo history's too
    const std::vector<edit::EditableLine> survivors = session().lines().lines();
    // Still short: dropped again, said once as a warning, then as an info line.
    spin->setValue(shortest + 0.003);
    waitIdle(w());
    QVERIFY(!session().result()->rerun->grid);
    QCOMPARE(w().logPanel()->text().count("Memory is short ("), 1);
    QVERIFY2(w().logPanel()->text().contains("Memory is still short (1 MiB available"),
             qPrintable(w().logPanel()->text()));

    memory.setProbe([] { return std::optional<std::uint64_t>(std::uint64_t(1) << 40); });
    spin->setValue(0.02);
    waitIdle(w());
    QVERIFY2(w().logPanel()->text().contains("Memory is available again"), qPrintable(w().logPanel()->text()));
    QVERIFY2(
        w().logPanel()->text().contains(QRegularExpression("Change lines.min_length [^\\n]* -> 0.02: [^\\n]*; ran in")),
        qPrintable(w().logPanel()->text()));
    QVERIFY(session().result()->rerun->grid);  // built again
    QCOMPARE(session().lines().size(), lines.size());
    for (const auto& l : lines) {  // where the refit's detection had them
      const bool survived =
          std::any_of(survivors.begin(), survivors.end(), [&](const auto& o) { return o.uid == l.uid; });
      if (!survived) continue;  // the dropped short line comes back as a new seam
      const edit::EditableLine* now = session().lines().find(l.uid);
      QVERIFY2(now, qPrintable(QString("line uid %1 is gone").arg(l.uid)));
      QVERIFY((now->p0 - l.p0).norm() < 1e-9 && (now->p1 - l.p1).norm() < 1e-9);
    }
    for (int k = 0; k < 4; ++k) session().undoStack()->undo();
    QCOMPARE(session().result(), first);
  }

  // A value the engine refuses: the editor says why, the result stays.
  void impossibleParameterIsMarkedAndNotApplied() {
    openThroughTheMenu(kTJoint);
    detect();
    const auto result = session().result();
    ParamEditor* editor = w().parametersPanel()->editor("passthrough.z");
    editor->setValue(Range{2.0, 1.0});  // inverted
    emit editor->edited();
    waitIdle(w());
    QCOMPARE(session().result(), result);
    QVERIFY(!editor->findChild<QuantityEdit*>()->toolTip().isEmpty());
    // Possible, but nothing is left: the re-run fails and the old result stays.
    editor->setValue(Range{50.0, 60.0});
    emit editor->edited();
    waitIdle(w());
    QCOMPARE(session().result(), result);
    QVERIFY(w().logPanel()->text().contains("failed"));
    QCOMPARE(w().parametersPanel()->config().edges.passthrough.z, Range{});
  }

  // Clicking a line's pixel selects its row; selecting a row highlights it in the view.
  void selectionFollowsBetweenViewAndTable() {
    openThroughTheMenu(kCorner);
    detect();
    SceneView* view = w().view();
    view->renderFull();
    const edit::EditableLine& line = session().lines().lines()[1];
    const QPoint pixel = view->screenPosition(0.5 * (line.p0 + line.p1));
    QVERIFY(view->rect().contains(pixel));
    QTest::mouseClick(view->vtkWidget(), Qt::LeftButton, {}, pixel);
    QApplication::processEvents();
    QCOMPARE(session().selection(), std::vector<int>{line.uid});
    QTableView* table = w().linesPanel()->table();
    const QModelIndexList rows = table->selectionModel()->selectedRows();
    QCOMPARE(rows.size(), 1);
    QCOMPARE(rows.front().data(LinesModel::UidRole).toInt(), line.uid);
    QVERIFY(w().statusText().contains(QString("Line %1").arg(line.uid)));

    // Table to view: another row, and its pixel turns to the highlight colour.
    const edit::EditableLine& other = session().lines().lines()[0];
    const QImage plain = view->grabView();
    const QPoint at = view->screenPosition(0.5 * (other.p0 + other.p1));
    table->selectRow(w().linesPanel()->filter()->mapFromSource(w().linesPanel()->model()->index(0, 0)).row());
    QApplication::processEvents();
    QCOMPARE(session().selection(), std::vector<int>{other.uid});
    const QImage lit = view->grabView();
    const QColor c = lit.pixelColor(at * lit.devicePixelRatio());
    QVERIFY2(
        c.red() > 200 && c.green() > 180 && c.blue() < 140,
        qPrintable(QString("highlight at the line, got %1 (before %2)").arg(c.name(), plain.pixelColor(at).name())));
    // A click on empty space clears the selection.
    QTest::mouseClick(view->vtkWidget(), Qt::LeftButton, {}, QPoint(5, 5));
    QApplication::processEvents();
    QVERIFY(session().selection().empty());
  }

  // A file dropped on the window opens; it then is the first of File > Recent files,
  // and a click on one of its points shows the coordinates and the plane.
  void dropOpensAndRecentFilesReopen() {
    QMimeData* data = new QMimeData;
    data->setUrls({QUrl::fromLocalFile(sourcePath(kCorner))});
    QDropEvent drop(QPointF(300, 300), Qt::CopyAction, data, Qt::LeftButton, Qt::NoModifier);
    // Straight to the window's event(): QApplication only routes a drop that a real drag began.
    static_cast<QObject&>(w()).event(&drop);
    QVERIFY(drop.isAccepted());
    waitIdle(w());
    QVERIFY2(session().hasCloud(), qPrintable(w().lastError()));
    QCOMPARE(session().sources().front().path, sourcePath(kCorner));
    delete data;
    QMenu* recent = w().findChild<QMenu*>("menuRecent");
    QVERIFY(!recent->actions().isEmpty());
    QCOMPARE(recent->actions().front()->toolTip(), sourcePath(kCorner));

    detect();
    SceneView* view = w().view();
    view->renderFull();
    // A point of the largest plane (the table) near the view's left edge, where nothing
    // stands in front of it.
    const auto& table = session().result()->planes.front();
    const QPoint aim(view->width() / 10, view->height() / 2);
    QPoint best(-1, -1);
    for (std::size_t k = 0; k < table.inliers.size(); k += 7) {
      const QPoint p = view->screenPosition(session().cloud()->points[table.inliers[k]].cast<double>());
      if (best.x() < 0 || (p - aim).manhattanLength() < (best - aim).manhattanLength()) best = p;
    }
    QVERIFY((best - aim).manhattanLength() < 20);
    QTest::mouseClick(view->vtkWidget(), Qt::LeftButton, {}, best);
    QApplication::processEvents();
    QVERIFY2(w().statusText().startsWith("Point "), qPrintable(w().statusText()));
    QVERIFY2(w().statusText().contains(QString("plane %1").arg(table.id)), qPrintable(w().statusText()));

    // Reopening from the menu: the guard asks first (the detection is unsaved).
    answerNextMessageBox("unsavedBox", QMessageBox::Discard);
    recent->actions().front()->trigger();
    waitIdle(w());
    QVERIFY(session().lines().empty());  // a fresh document of the same cloud
  }

  // Undo and redo of a keep through the table's check box.
  void keepCheckBoxIsUndoable() {
    openThroughTheMenu(kCorner);
    detect();
    QTableView* table = w().linesPanel()->table();
    const QModelIndex keep = table->model()->index(0, LinesModel::Keep);
    const int uid = keep.data(LinesModel::UidRole).toInt();
    const bool was = session().lines().find(uid)->kept;
    table->model()->setData(keep, was ? Qt::Unchecked : Qt::Checked, Qt::CheckStateRole);
    QCOMPARE(session().lines().find(uid)->kept, !was);
    QAction* undo = w().findChild<QAction*>("actionUndo");
    QVERIFY(undo && undo->isEnabled());
    undo->trigger();
    QCOMPARE(session().lines().find(uid)->kept, was);
    w().findChild<QAction*>("actionRedo")->trigger();
    QCOMPARE(session().lines().find(uid)->kept, !was);
  }

  // A cloud beyond the view's budget is drawn as an even subset, and the status bar
  // says so; View > Points drawn at most changes it at once, keeping the plane
  // colours, and is remembered.
  void aCloudBeyondTheDrawBudgetIsDrawnAsAnEvenSubset() {
    SceneView* view = w().view();
    view->setDrawBudget(100000);
    openThroughTheMenu(kTJoint);
    CloudActor* cloud = view->cloudActor();
    QCOMPARE(cloud->pointCount(), std::size_t(100000));
    QVERIFY(cloud->finiteCount() > 250000);
    QVERIFY2(w().statusText().contains("Drawing an even 0.1 M of the cloud's"), qPrintable(w().statusText()));
    QVERIFY(w().logPanel()->text().contains("Drawing an even 0.1 M"));
    detect();
    w().action("actionColorPlane")->trigger();
    QCOMPARE(cloud->colorMode(), ColorMode::Plane);
    // Even: each plane's share of the drawn points is its share of the cloud.
    const auto result = session().result();
    // Each drawn point's label is the plane whose inliers hold it.
    auto labelsMatchTheInliers = [&] {
      std::vector<int> truth(session().cloud()->size(), -1);
      for (const auto& plane : result->planes)
        for (std::uint32_t i : plane.inliers) truth[i] = plane.id;
      const std::vector<std::uint32_t>& shown = cloud->drawnPoints();
      for (std::size_t k = 0; k < shown.size(); ++k)
        if (cloud->drawnPlane(k) != truth[shown[k]])
          return QString("drawn point %1 (cloud point %2): label %3, inliers of plane %4")
              .arg(k)
              .arg(shown[k])
              .arg(cloud->drawnPlane(k))
              .arg(truth[shown[k]]);
      return QString();
    };
    QCOMPARE(labelsMatchTheInliers(), QString());
    const std::vector<std::uint32_t> drawn = cloud->drawnPoints();
    for (const auto& plane : result->planes) {
      std::size_t in = 0;
      for (std::uint32_t i : drawn) in += cloud->planeOf(i) == plane.id;
      const double all = double(plane.inliers.size()) / double(cloud->finiteCount());
      const double shown = double(in) / double(drawn.size());
      QVERIFY2(
          std::abs(shown - all) < 0.01,
          qPrintable(QString("plane %1: %2 of the drawn points, %3 of the cloud").arg(plane.id).arg(shown).arg(all)));
    }
    QMenu* menu = w().findChild<QMenu*>("menuDrawnPoints");
    QVERIFY(menu);
    QAction* one = nullptr;
    for (QAction* a : menu->actions())
      if (a->text() == "1 million") one = a;
    QVERIFY(one);
    one->trigger();
    QCOMPARE(cloud->pointCount(), cloud->finiteCount());
    QCOMPARE(cloud->colorMode(), ColorMode::Plane);
    QCOMPARE(labelsMatchTheInliers(), QString());  // rebuilt for the new drawn points
    const std::uint32_t inlier = result->planes.front().inliers.front();
    QCOMPARE(cloud->planeOf(inlier), result->planes.front().id);
    QCOMPARE(QSettings().value("view/maxDrawnPoints").toULongLong(), 1000000ULL);
    // A new window starts with the remembered budget.
    seamline::testing::closeMainWindow(window_);
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
    QCOMPARE(w().view()->drawBudget(), std::size_t(1000000));
    QSettings().remove("view/maxDrawnPoints");
  }
};

SEAMLINE_GUI_TEST_MAIN(WorkbenchTest)
#include "test_workbench.moc"
