// Path seams in the workbench (issue 24, items 5 and 6), through the real
// widgets under xvfb-run: the curved seam of a pipe on a plate is listed in the
// lines table with its kind, kept or dropped from there, trimmed, reversed and
// deleted in the inspector (each one undo step), saved with the session,
// exported as the paths file `detect-edges --curves` writes and turned into
// the program `seamline-cli poses` makes of that file; a cloud with two marker
// strokes gives two colour paths, each edited on its own from the colour tool's
// chooser, both exported and both in the program. A path's own weld settings
// (the Poses panel) reach the program and the session file.
#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QHeaderView>
#include <QMessageBox>
#include <QPushButton>
#include <QTableView>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <memory>

#include "app/panels/colour_panel.h"
#include "app/panels/lines_model.h"
#include "app/panels/lines_panel.h"
#include "app/panels/path_box.h"
#include "app/panels/poses_panel.h"
#include "app/part_report.h"
#include "app/program_export.h"
#include "app/seam_paths.h"
#include "app/tools/poses_tool.h"
#include "app/tools/torch_tool.h"
#include "app/torch_check.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "core/cloud_io.h"
#include "gui/gui_support.h"
#include "seam/paths_file.h"
#include "sim/scenes.h"
#include "sim/simulator.h"
#include "support/seam_match.h"
#include "ui_colour_panel.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::answerNextFileDialog;
using seamline::testing::answerNextMessageBox;
using seamline::testing::tempPath;
using seamline::testing::waitIdle;

namespace {

using Run = seamline::testing::ProgramRun;
Run cli(const QStringList& args) { return seamline::testing::runProgram("seamline-cli", args); }
QByteArray slurp(const QString& path) { return seamline::testing::fileBytes(path); }

// The largest distance from the path's samples to the polyline, m.
double worstDistance(const std::vector<OrientedPoint>& path, const std::vector<Eigen::Vector3d>& truth) {
  double worst = 0;
  for (const auto& q : path) worst = std::max(worst, seamline::testing::distanceToPolyline(q.position, truth));
  return worst;
}

}  // namespace

class PathsTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;

  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }
  PathEdits& edits() { return *w().workbench()->pathEdits(); }

  void open(const QString& path) {
    if (session().isModified() && session().hasCloud()) answerNextMessageBox("unsavedBox", QMessageBox::Discard);
    answerNextFileDialog(path);
    w().action("actionOpenCloud")->trigger();
    waitIdle(w());
    QVERIFY2(session().hasCloud(), qPrintable(w().lastError()));
  }

  // The pipe scene written as the CLI's `generate` would, opened and detected.
  sim::SimOutput openPipe(const QString& pcd) {
    SimParams params;
    params.distance = 0.6;
    sim::SimOutput out = sim::simulate("pipe", params);
    saveCloudPcd(out.cloud, pcd.toStdString());
    open(pcd);
    w().action("actionDetect")->trigger();
    waitIdle(w());
    return out;
  }

  // A plate with two marker strokes: the loop scene's 50 mm circle and a
  // straight 140 mm stroke beside it.
  sim::SimOutput twoStrokes() {
    SimParams params;
    sim::Scene scene = sim::makeScene("loop", params);
    sim::Marker stroke = scene.markers.front();
    stroke.centreline.clear();
    for (double x = -0.07; x <= 0.07 + 1e-9; x += 0.0005) stroke.centreline.emplace_back(x, -0.08, 0.008);
    scene.markers.push_back(stroke);
    return sim::simulate(scene, params, sim::makeCamera(params, scene));
  }

  int tableRowOfPath(int id) {
    LinesPanel* panel = w().linesPanel();
    return panel->filter()->mapFromSource(panel->model()->index(panel->model()->rowOfPath(id), 0)).row();
  }

  void clickRow(int row) {
    QTableView* table = w().linesPanel()->table();
    table->scrollTo(table->model()->index(row, LinesModel::Id));
    const QRect r = table->visualRect(table->model()->index(row, LinesModel::Id));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, r.center());
  }

  const OrientedPath* curve() {
    for (const auto& p : session().paths())
      if (isCurve(p) && p.kept) return &p;
    return nullptr;
  }

 private slots:
  void init() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
  }
  void cleanup() { seamline::testing::closeMainWindow(window_); }

  // The pipe's fillet: listed as a circle, on the simulator's circle, the same
  // paths file as detect-edges --curves, and the same program as
  // seamline-cli poses on it once the lines are dropped.
  void curvesAreListedAndExportedAsTheCliDoes() {
    const QString pcd = tempPath("pipe.pcd");
    const sim::SimOutput out = openPipe(pcd);
    QVERIFY2(session().result(), qPrintable(w().lastError()));
    const OrientedPath* c = curve();
    QVERIFY2(c, "the pipe's fillet is a kept curved seam");
    QCOMPARE(QString::fromStdString(c->kind), QString("circle"));
    QVERIFY(!out.truth.curves.empty());
    const double worst = worstDistance(c->points, out.truth.curves.front().points);
    qInfo("fillet: %zu samples, %.1f mm long, at most %.2f mm from the true circle", c->points.size(),
          pathLength(c->points) * 1000, worst * 1000);
    QVERIFY(worst < 0.003);
    // In the table, after the lines, with its kind.
    LinesModel* model = w().linesPanel()->model();
    const int row = model->rowOfPath(c->id);
    QCOMPARE(row, int(session().lines().size()) + int(c - session().paths().data()));
    QCOMPARE(model->index(row, LinesModel::Kind).data().toString(), QString("circle"));
    QCOMPARE(model->index(row, LinesModel::Id).data().toString(), QString::fromStdString(pathLabel(*c)));
    if (!session().lines().empty()) QCOMPARE(model->index(0, LinesModel::Kind).data().toString(), QString("line"));

    // The part report lists it with its kind and length.
    ReportInput report;
    report.session = &session();
    const QString html = reportHtml(report, "");
    const QString reportRow = QString("<td>%1</td><td>circle</td>").arg(QString::fromStdString(pathLabel(*c)));
    QVERIFY2(html.contains(reportRow), qPrintable(html));
    QVERIFY(html.contains(QString::number(pathLength(c->points) * 1000, 'f', 1)));

    const QString gui = tempPath("gui.paths"), ref = tempPath("cli.paths");
    // The convex curve (the pipe's top end) is dropped as a convex line is; keep
    // all to compare with the CLI, which writes every curve.
    std::vector<int> ids;
    for (const auto& p : session().paths()) ids.push_back(p.id);
    QVERIFY(edits().setKept(ids, true));
    QVERIFY(edits().exportPaths(gui, false));
    Run r = cli({"detect-edges", pcd, "-o", tempPath("cli.lines"), "--curves", ref});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QCOMPARE(slurp(gui), slurp(ref));
    session().undoStack()->undo();  // the convex curve dropped again

    // Only the fillet in the program: lines dropped.
    std::vector<int> uids;
    for (const auto& l : session().lines().lines()) uids.push_back(l.uid);
    w().workbench()->edits()->setKept(uids, false);
    const QString fillet = tempPath("fillet.paths");
    QVERIFY(edits().exportPaths(fillet, false));
    for (const char* format : {"rapid", "urscript"}) {
      const QString ext = QString(format) == "rapid" ? ".mod" : ".script";
      const QString program = tempPath(QString("gui") + ext), cliProgram = tempPath(QString("cli") + ext);
      ProgramRequest request;
      request.path = program;
      request.format = QString(format) == "rapid" ? poses::ProgramFormat::rapid : poses::ProgramFormat::urscript;
      writeProgramFile(session(), request);
      r = cli({"poses", fillet, "-o", cliProgram, "--format", format, "--source",
               QString::fromStdString(programSource(session()))});
      QVERIFY2(r.code == 0, qPrintable(r.err));
      QCOMPARE(slurp(program), slurp(cliProgram));
    }
  }

  // Selected in the table, the curve is trimmed, reversed, dropped and deleted
  // in the inspector, each one undo step that undo returns exactly; the session
  // file keeps the edited curve and its kind.
  void curvesAreEditedAsPathsWithUndo() {
    openPipe(tempPath("pipe-edit.pcd"));
    const OrientedPath* c = curve();
    QVERIFY(c);
    const OrientedPath original = *c;
    const int id = original.id;
    clickRow(tableRowOfPath(id));
    QCOMPARE(session().pathSelection(), std::vector<int>{id});
    QVERIFY(session().selection().empty());  // the line tools see no path
    PathBox* box = w().findChild<PathBox*>("pathBox");
    QVERIFY(box && box->isVisible());
    QUndoStack* undo = session().undoStack();
    const int base = undo->count();

    box->trimLength()->setValue(10);
    QTest::mouseClick(box->trimStartButton(), Qt::LeftButton);
    const OrientedPath* t = findPath(session().paths(), id);
    QVERIFY(std::abs(pathLength(t->points) - (pathLength(original.points) - 0.010)) < 1e-4);
    QVERIFY((t->points.back().position - original.points.back().position).norm() < 1e-12);
    QTest::mouseClick(box->reverseButton(), Qt::LeftButton);
    t = findPath(session().paths(), id);
    QVERIFY((t->points.front().position - original.points.back().position).norm() < 1e-12);
    QVERIFY((t->points.front().tangent + original.points.back().tangent).norm() < 1e-12);
    QCOMPARE(undo->count(), base + 2);
    // Dropped with its Keep box in the table.
    LinesModel* model = w().linesPanel()->model();
    QVERIFY(model->setData(model->index(model->rowOfPath(id), LinesModel::Keep), Qt::Unchecked, Qt::CheckStateRole));
    QVERIFY(!findPath(session().paths(), id)->kept);
    QCOMPARE(undo->count(), base + 3);

    // Saved and opened again: the edited curve, its kind and its flag.
    const QString file = tempPath("pipe.seamline");
    QVERIFY(w().workbench()->documents()->saveSession(file));
    const OrientedPath edited = *findPath(session().paths(), id);
    w().workbench()->documents()->openSession(file);
    waitIdle(w());
    QVERIFY2(findPath(session().paths(), id), qPrintable(w().lastError()));
    QCOMPARE(findPath(session().paths(), id)->kind, std::string("circle"));
    QVERIFY(!findPath(session().paths(), id)->kept);
    QVERIFY((findPath(session().paths(), id)->points.front().position - edited.points.front().position).norm() < 1e-9);
    QCOMPARE(findPath(session().paths(), id)->points.size(), edited.points.size());

    // Deleted (the Delete key's action), then every step undone: the detected curve exactly.
    session().setPathSelection({id});
    w().action("actionDeleteLines")->trigger();
    QVERIFY(!findPath(session().paths(), id));
    QVERIFY(session().pathSelection().empty());
    session().undoStack()->undo();  // back, and selected again
    QCOMPARE(session().pathSelection(), std::vector<int>{id});
    // A click on the view's empty background selects nothing: the path goes too,
    // so the Delete key cannot remove a path the operator no longer sees selected.
    QTest::mouseClick(w().view()->vtkWidget(), Qt::LeftButton, {}, QPoint(4, 4));
    QApplication::processEvents();
    QVERIFY(session().pathSelection().empty());
    QVERIFY(!box->isVisible());
    while (session().undoStack()->canUndo()) session().undoStack()->undo();
    QVERIFY(findPath(session().paths(), id));
  }

  // A selected path gets weld settings of its own in the Poses panel (one undo
  // step each): reversed, a 20 mm step; the program follows them and the session
  // file keeps them under the path's id.
  void pathsTakeTheirOwnWeldSettings() {
    openPipe(tempPath("pipe-weld.pcd"));
    const OrientedPath* c = curve();
    QVERIFY(c);
    const OrientedPath fillet = *c;
    session().setPathSelection({fillet.id});
    PosesPanel& panel = *w().tool<PosesTool>()->panel();
    QCOMPARE(panel.shownSeam(), pathSeamKey(fillet.id));
    const int base = session().undoStack()->count();
    panel.ownSettings()->click();
    QDoubleSpinBox* step = panel.seamField(PosesPanel::Step);
    step->setFocus();
    step->selectAll();
    QTest::keyClicks(step, "20");
    QTest::keyClick(step, Qt::Key_Return);
    panel.reverse()->click();
    QCOMPARE(session().undoStack()->count(), base + 3);
    const poses::SeamSettings own = session().weld().forSeam(pathSeamKey(fillet.id));
    QVERIFY(own.reverse);
    QCOMPARE(own.pose.step, 0.02);

    std::vector<int> uids;
    for (const auto& l : session().lines().lines()) uids.push_back(l.uid);
    if (!uids.empty()) w().workbench()->edits()->setKept(uids, false);
    const poses::PoseSet set = programPoses(session(), ProgramRequest{});
    QCOMPARE(set.seams.size(), std::size_t(1));
    const poses::SeamPoses& seam = set.seams.front();
    QVERIFY(seam.settings.reverse);
    // Reversed: the first weld pose is the path's last sample (to the 6 decimals of a paths file).
    QVERIFY((seam.poses[1].position - fillet.points.back().position).norm() < 2e-6);
    const int welds = int(seam.poses.size()) - 2;
    QVERIFY2(std::abs(welds - (pathLength(fillet.points) / 0.02 + 1)) <= 1, qPrintable(QString::number(welds)));
    QVERIFY(welds < pathLength(fillet.points) / 0.01);  // fewer than the 10 mm default gives

    const QString file = tempPath("pipe-weld.seamline");
    QVERIFY(w().workbench()->documents()->saveSession(file));
    QVERIFY(slurp(file).contains("\"path\": " + QByteArray::number(fillet.id)));
    w().workbench()->documents()->openSession(file);
    waitIdle(w());
    QVERIFY2(session().weld().hasOwn(pathSeamKey(fillet.id)), qPrintable(w().lastError()));
    QVERIFY(session().weld().forSeam(pathSeamKey(fillet.id)) == own);
  }

  // The Torch panel checks the curve as it checks lines: the torch drawn along
  // it, its clearance in the lines table's path row and in the report.
  void curvesAreCheckedForTorchClearance() {
    openPipe(tempPath("pipe-torch.pcd"));
    const OrientedPath* c = curve();
    QVERIFY(c);
    const int key = pathSeamKey(c->id);
    session().setPathSelection({c->id});
    TorchTool& torch = *w().tool<TorchTool>();
    torch.activate();
    QApplication::processEvents();
    QCOMPARE(torch.shownSeam(), key);
    QVERIFY(torch.checkClearance());
    waitIdle(w());
    const SeamTorch* s = torch.check().find(key);
    QVERIFY(s && s->checked);
    QVERIFY(s->poses.size() >= 4);
    // The torch is at the path's poses: the first weld pose on the path's start.
    QVERIFY((s->poses[1].position - c->points.front().position).norm() < 1e-9);
    qInfo("fillet: nearest %.1f mm, %zu of %zu poses flagged", s->clearance.nearest * 1000, s->clearance.flagged.size(),
          s->poses.size());
    LinesModel* model = w().linesPanel()->model();
    const QString cell = model->index(model->rowOfPath(c->id), LinesModel::Clearance).data().toString();
    QVERIFY2(cell.startsWith("nearest"), qPrintable(cell));
    ReportInput report;
    report.session = &session();
    report.torch = &torch.check();
    QVERIFY(reportHtml(report, "").contains(cell.toHtmlEscaped()));
  }

  // Two strokes, two colour paths, each on its true centreline; the chooser
  // edits one; both are exported as a paths file and both are in the program.
  void twoColourPathsFromOneCloud() {
    const sim::SimOutput out = twoStrokes();
    QCOMPARE(out.truth.paths.size(), std::size_t(2));
    const QString pcd = tempPath("two-strokes.pcd");
    saveCloudPcd(out.cloud, pcd.toStdString());
    open(pcd);
    w().action("actionColourSeam")->setChecked(true);
    ColourPanel* panel = w().colourPanel();
    QVERIFY(panel->ui()->everyBlob->isChecked());
    panel->ui()->extract->click();
    waitIdle(w());
    QCOMPARE(session().paths().size(), std::size_t(2));
    for (const auto& p : session().paths()) {
      QVERIFY(!isCurve(p));
      // Each path lies on one of the two strokes.
      const double d =
          std::min(worstDistance(p.points, out.truth.paths[0]), worstDistance(p.points, out.truth.paths[1]));
      qInfo("%s: %.1f mm, at most %.2f mm from its stroke", pathLabel(p).c_str(), pathLength(p.points) * 1000,
            d * 1000);
      QVERIFY(d < 0.003);
    }
    QVERIFY(std::abs(pathLength(session().paths()[0].points) - pathLength(session().paths()[1].points)) > 0.05);
    // The chooser: the second path alone is reversed.
    QComboBox* chooser = panel->ui()->pathChoice;
    QCOMPARE(chooser->count(), 3);                 // all, P1, P2
    QCOMPARE(chooser->currentData().toInt(), -1);  // all of them, to begin with
    const std::vector<OrientedPath> before = session().paths();
    chooser->setCurrentIndex(chooser->findData(before[1].id));
    panel->ui()->reverse->click();
    QVERIFY(session().paths()[0] == before[0]);
    QVERIFY((session().paths()[1].points.front().position - before[1].points.back().position).norm() < 1e-12);
    session().undoStack()->undo();
    QVERIFY(session().paths() == before);

    // Exported: a paths file of both; the program has both seams. A failed
    // export's text in the status bar gives way to the next one's success.
    QVERIFY(!edits().exportPaths(tempPath(""), false));
    QVERIFY2(w().statusText().contains("Export failed"), qPrintable(w().statusText()));
    const QString file = tempPath("two.paths");
    QVERIFY(edits().exportPaths(file, false));
    QVERIFY2(w().statusText().startsWith("Exported 2 path(s)"), qPrintable(w().statusText()));
    const seam::PathsFile written = seam::readPathsFile(file.toStdString());
    QCOMPARE(written.seams.size(), std::size_t(2));
    const poses::PoseSet set = programPoses(session(), ProgramRequest{});
    QCOMPARE(set.seams.size(), std::size_t(2));

    // P2's own weld settings do not pass to another path that takes its id:
    // extracted again, they go in the same undo step.
    session().setPathSelection({before[1].id});
    PosesPanel& poses = *w().tool<PosesTool>()->panel();
    poses.ownSettings()->click();
    QVERIFY(session().weld().hasOwn(pathSeamKey(before[1].id)));
    // Unchecked, one path: the largest blob's (the circle).
    panel->ui()->everyBlob->setChecked(false);
    panel->ui()->extract->click();
    waitIdle(w());
    QCOMPARE(session().paths().size(), std::size_t(1));
    QVERIFY(!session().weld().hasOwn(pathSeamKey(before[1].id)));
    session().undoStack()->undo();
    QCOMPARE(session().paths().size(), std::size_t(2));
    QVERIFY(session().weld().hasOwn(pathSeamKey(before[1].id)));
  }
};

int main(int argc, char** argv) {
  return seamline::testing::runGuiTest(argc, argv, [](int c, char** v) {
    PathsTest t;
    return QTest::qExec(&t, c, v);
  });
}

#include "test_paths.moc"
