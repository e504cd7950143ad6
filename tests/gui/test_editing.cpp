// The line tools through the real widgets (QtTest, under xvfb-run): typed values
// in the inspector, drags in the view (one undo step each), trim, length, delete,
// add by two picks, box selection, the pass-through box, edits through a re-run.
#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QTest>

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <memory>

#include "app/panels/inspector_panel.h"
#include "app/panels/lines_model.h"
#include "app/panels/lines_panel.h"
#include "app/panels/param_editor.h"
#include "app/panels/parameters_panel.h"
#include "app/panels/passthrough_panel.h"
#include "app/panels/quantity_edit.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "edges/edge_pipeline.h"
#include "edges/passthrough.h"
#include "edit/line_ops.h"
#include "gui/gui_support.h"
#include "ui_inspector_panel.h"
#include "ui_main_window.h"
#include "ui_passthrough_panel.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::sourcePath;
using seamline::testing::waitIdle;

namespace {
constexpr double kTenthMm = 1e-4;  // m
}

class EditingTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }
  SceneView& view() { return *w().view(); }
  Ui::InspectorPanel& inspector() { return *w().inspector()->ui(); }

  void openCornerAndDetect() {
    w().workbench()->documents()->openClouds({sourcePath("data/samples/corner_kinect.pcd")});
    waitIdle(w());
    w().workbench()->detection()->detect();
    waitIdle(w());
    QVERIFY2(session().result(), qPrintable(w().lastError()));
    view().renderFull();
  }

  QPoint pixelOf(const Eigen::Vector3d& p) { return view().screenPosition(p); }

  // Selects a line the way an operator does: a click on its pixel.
  void clickLine(int uid, bool ctrl = false) {
    const edit::EditableLine* l = session().lines().find(uid);
    QVERIFY(l);
    // A point a third along: the middle of a seam can hide behind a corner sphere.
    const QPoint at = pixelOf(l->p0 + (l->p1 - l->p0) / 3.0);
    QCOMPARE(view().lineAt(at), uid);
    QTest::mouseClick(view().vtkWidget(), Qt::LeftButton, ctrl ? Qt::ControlModifier : Qt::NoModifier, at);
    QApplication::processEvents();
  }

  // A press, a few moves, a release: what a hand does.
  void dragInView(QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QWidget* target = view().vtkWidget();
    QTest::mousePress(target, Qt::LeftButton, modifiers, from);
    for (int k = 1; k <= 5; ++k) {
      const QPoint p = from + (to - from) * k / 5;
      QMouseEvent move(QEvent::MouseMove, p, target->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, modifiers);
      QApplication::sendEvent(target, &move);
      QApplication::processEvents();
    }
    QTest::mouseRelease(target, Qt::LeftButton, modifiers, to);
    QApplication::processEvents();
  }

  // The pixel of a table point (the largest plane) nearest to `aim`: a pick there finds the cloud.
  QPoint tablePixelNear(const QPoint& aim) {
    const auto& table = session().result()->planes.front();
    QPoint best(-1000, -1000);
    for (std::size_t k = 0; k < table.inliers.size(); k += 5) {
      const QPoint p = pixelOf(session().cloud()->points[table.inliers[k]].cast<double>());
      if ((p - aim).manhattanLength() < (best - aim).manhattanLength()) best = p;
    }
    return best;
  }

  Eigen::Vector3d viewDirection() {
    double d[3];
    view().vtkWidget()->renderWindow()->GetRenderers()->GetFirstRenderer()->GetActiveCamera()->GetDirectionOfProjection(
        d);
    return Eigen::Vector3d(d[0], d[1], d[2]).normalized();
  }

 private slots:
  void init() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
    openCornerAndDetect();
  }

  void cleanup() { seamline::testing::closeMainWindow(window_); }

  // Inspector: move by typed values; undo and redo restore exactly.
  void translateByTypedValues() {
    const int uid = session().lines().lines()[0].uid;
    clickLine(uid);
    QCOMPARE(session().selection(), std::vector<int>{uid});
    const edit::LineSet before = session().lines();
    const edit::EditableLine original = *before.find(uid);
    inspector().dx->setValue(10);
    inspector().dy->setValue(-5);
    inspector().dz->setValue(2.5);
    inspector().moveBy->click();
    const edit::EditableLine moved = *session().lines().find(uid);
    const Eigen::Vector3d by(0.010, -0.005, 0.0025);
    QVERIFY((moved.p0 - (original.p0 + by)).norm() < kTenthMm);
    QVERIFY((moved.p1 - (original.p1 + by)).norm() < kTenthMm);
    QVERIFY(moved.edited);
    const edit::LineSet after = session().lines();
    session().undoStack()->undo();
    QVERIFY(session().lines() == before);  // bit for bit
    session().undoStack()->redo();
    QVERIFY(session().lines() == after);
    // The inspector shows the new endpoint in mm.
    QVERIFY(std::abs(inspector().startX->value() - moved.p0.x() * 1000) < 0.01);
  }

  // A drag of the selected line moves it in the view plane, as one undo step.
  void translateByDragAndAlongTheLine() {
    const int uid = session().lines().lines()[0].uid;
    clickLine(uid);
    const edit::EditableLine original = *session().lines().find(uid);
    const int steps = session().undoStack()->count();
    const QPoint from = pixelOf(original.p0 + (original.p1 - original.p0) / 3.0);
    const QPoint to = from + QPoint(40, -25);
    const ScreenProjection proj = view().projection();
    dragInView(from, to);
    QCOMPARE(session().undoStack()->count(), steps + 1);  // one step for the whole drag
    const edit::EditableLine moved = *session().lines().find(uid);
    const Eigen::Vector3d d0 = moved.p0 - original.p0, d1 = moved.p1 - original.p1;
    QVERIFY((d0 - d1).norm() < 1e-9);                   // a translation
    QVERIFY(std::abs(d0.dot(viewDirection())) < 1e-6);  // in the view plane
    QVERIFY(d0.norm() > 0.005);
    // Where the grabbed point went: under the mouse, on the view plane through it.
    const Eigen::Vector3d grabbed = moved.p0 + (moved.p1 - moved.p0) / 3.0;
    Eigen::Vector2d shown;
    QVERIFY(proj.toScreen(grabbed, shown));
    QVERIFY((shown - Eigen::Vector2d(to.x(), to.y()) * view().devicePixelRatioF()).norm() < 8.0);
    session().undoStack()->undo();
    QVERIFY(*session().lines().find(uid) == original);
    // A click on the selected line selects; it moves nothing.
    QVERIFY(session().undoStack()->canRedo());
    QTest::mouseClick(view().vtkWidget(), Qt::LeftButton, {}, from);
    QApplication::processEvents();
    QVERIFY(session().undoStack()->canRedo());  // no new step pushed the undone one away
    QVERIFY(*session().lines().find(uid) == original);

    // With Shift: only along the line.
    clickLine(uid);
    dragInView(from, from + QPoint(30, 30), Qt::ShiftModifier);
    const edit::EditableLine along = *session().lines().find(uid);
    const Eigen::Vector3d shift = along.p0 - original.p0;
    const Eigen::Vector3d dir = (original.p1 - original.p0).normalized();
    QVERIFY(shift.norm() > 1e-4);
    QVERIFY2((shift - shift.dot(dir) * dir).norm() < 1e-6,
             qPrintable(QString("moved %1 %2 %3 m, %4 m off the line's direction; drag steps now %5")
                            .arg(shift.x())
                            .arg(shift.y())
                            .arg(shift.z())
                            .arg((shift - shift.dot(dir) * dir).norm())
                            .arg(session().undoStack()->undoText())));
  }

  // The end handle moves one end; the ring turns the line about its middle.
  void dragAnEndAndTheRing() {
    const int uid = session().lines().lines()[1].uid;
    clickLine(uid);
    const edit::EditableLine original = *session().lines().find(uid);
    const QPoint end = pixelOf(original.p1);
    dragInView(end, end + QPoint(-20, 15));
    const edit::EditableLine moved = *session().lines().find(uid);
    QCOMPARE(moved.p0, original.p0);
    QVERIFY((moved.p1 - original.p1).norm() > 0.002);
    session().undoStack()->undo();
    QVERIFY(*session().lines().find(uid) == original);

    // The ring: around the middle, 0.6 of the length, facing the camera.
    const Eigen::Vector3d mid = 0.5 * (original.p0 + original.p1);
    const Eigen::Vector3d n = viewDirection();
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    const double radius = std::max(0.02, 0.6 * original.length());
    const QPoint a = pixelOf(mid + radius * u), b = pixelOf(mid + radius * (std::cos(0.4) * u + std::sin(0.4) * v));
    dragInView(a, b);
    const edit::EditableLine turned = *session().lines().find(uid);
    QVERIFY(std::abs(turned.length() - original.length()) < 1e-9);
    QVERIFY((0.5 * (turned.p0 + turned.p1) - mid).norm() < 1e-9);
    const double angle = std::acos(
        std::clamp((turned.p1 - turned.p0).normalized().dot((original.p1 - original.p0).normalized()), -1.0, 1.0));
    QVERIFY2(angle > 0.05, qPrintable(QString("turned by %1 rad").arg(angle)));
  }

  // Length by number (keeping the middle), then Delete; each undoes.
  void lengthAndDelete() {
    const int uid = session().lines().lines()[2].uid;
    clickLine(uid);
    const edit::EditableLine original = *session().lines().find(uid);
    inspector().anchor->setCurrentIndex(2);  // keep middle
    inspector().length->setValue(150.0);
    const edit::EditableLine shorter = *session().lines().find(uid);
    QVERIFY(std::abs(shorter.length() - 0.150) < kTenthMm);
    QVERIFY((0.5 * (shorter.p0 + shorter.p1) - 0.5 * (original.p0 + original.p1)).norm() < kTenthMm);
    w().findChild<QAction*>("actionDeleteLines")->trigger();
    QCOMPARE(session().lines().find(uid), nullptr);
    // Nothing selected: the fields are empty, not the deleted line's.
    QVERIFY(session().selection().empty());
    for (const QDoubleSpinBox* spin : {inspector().startX, inspector().endZ, inspector().length})
      QCOMPARE(spin->text(), QString(" mm"));
    QVERIFY(inspector().direction->text().isEmpty());
    QVERIFY(inspector().name->text().isEmpty());
    session().undoStack()->undo();
    QVERIFY(*session().lines().find(uid) == shorter);
    session().undoStack()->undo();
    QVERIFY(*session().lines().find(uid) == original);
  }

  // Two crossing lines drawn by hand, selected by clicks, trimmed to their crossing.
  void trimTwoCrossingLines() {
    // On the table, in its own plane: an X of two lines that really cross.
    const auto& table = session().result()->planes.front();
    const Eigen::Vector3d n = table.model.normal, c = table.centroid;
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    const Eigen::Vector3d base = c + 0.25 * u;  // off the part
    w().workbench()->edits()->apply([&](const edit::LineSet& s) {
      return edit::addLine(s, base - 0.08 * u - 0.05 * v, base + 0.06 * u + 0.04 * v);
    });
    w().workbench()->edits()->apply([&](const edit::LineSet& s) {
      return edit::addLine(s, base - 0.05 * u + 0.07 * v, base + 0.04 * u - 0.06 * v);
    });
    const int a = edit::kHandUidBase, b = edit::kHandUidBase + 1;
    const edit::EditableLine la = *session().lines().find(a), lb = *session().lines().find(b);
    Eigen::Vector3d cross, onB;
    QVERIFY(edit::closestPoints(la.p0, la.p1, lb.p0, lb.p1, cross, onB));
    QVERIFY((cross - onB).norm() < 1e-9);
    view().renderFull();
    clickLine(a);
    clickLine(b, true);
    QCOMPARE(session().selection().size(), std::size_t(2));
    QVERIFY(inspector().trimBoth->isEnabled());
    inspector().trimBoth->click();
    const edit::EditableLine ta = *session().lines().find(a), tb = *session().lines().find(b);
    const double ea = std::min((ta.p0 - cross).norm(), (ta.p1 - cross).norm());
    const double eb = std::min((tb.p0 - cross).norm(), (tb.p1 - cross).norm());
    QVERIFY2(ea < kTenthMm && eb < kTenthMm, "both lines end at the crossing within 0.1 mm");
    session().undoStack()->undo();
    QVERIFY(*session().lines().find(a) == la);
  }

  // Two hand lines on the table that cross: a (the smaller uid) and b.
  std::pair<int, int> addCrossingLines() {
    const auto& table = session().result()->planes.front();
    const Eigen::Vector3d n = table.model.normal, c = table.centroid;
    const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
    const Eigen::Vector3d base = c + 0.25 * u;  // off the part
    w().workbench()->edits()->apply([&](const edit::LineSet& s) {
      return edit::addLine(s, base - 0.08 * u - 0.05 * v, base + 0.02 * u + 0.01 * v);
    });
    w().workbench()->edits()->apply([&](const edit::LineSet& s) {
      return edit::addLine(s, base - 0.05 * u + 0.07 * v, base + 0.04 * u - 0.06 * v);
    });
    view().renderFull();
    return {edit::kHandUidBase, edit::kHandUidBase + 1};
  }

  // Trim to trims the line selected first, whichever uid is smaller: the
  // selection keeps its order (in the view and in the table).
  void trimToFollowsTheOrderOfSelection() {
    const auto [a, b] = addCrossingLines();
    const edit::EditableLine la = *session().lines().find(a), lb = *session().lines().find(b);
    Eigen::Vector3d onA, onB;
    QVERIFY(edit::closestPoints(la.p0, la.p1, lb.p0, lb.p1, onA, onB));
    clickLine(b);
    clickLine(a, true);
    QCOMPARE(session().selection(), (std::vector<int>{b, a}));
    QVERIFY(inspector().summary->text().contains("line H2"));  // the inspector shows the first selected
    QVERIFY(inspector().trimTo->isEnabled());
    inspector().trimTo->click();
    const edit::EditableLine tb = *session().lines().find(b);
    QVERIFY2(std::min((tb.p0 - onB).norm(), (tb.p1 - onB).norm()) < kTenthMm, "b, selected first, ends at a");
    QVERIFY(*session().lines().find(a) == la);
    session().undoStack()->undo();
    QVERIFY(*session().lines().find(b) == lb);
    // The other order, through the table: a first, then b with Ctrl.
    QTableView* table = w().linesPanel()->table();
    auto rowOf = [&](int uid) {
      for (int r = 0; r < table->model()->rowCount(); ++r)
        if (table->model()->index(r, 0).data(Qt::UserRole + 1).toInt() == uid) return r;
      return -1;
    };
    session().setSelection({});
    auto clickRow = [&](int uid, Qt::KeyboardModifiers mod) {
      const int row = rowOf(uid);
      QVERIFY(row >= 0);
      table->scrollTo(table->model()->index(row, 1));
      const QRect r = table->visualRect(table->model()->index(row, 1));
      QTest::mouseClick(table->viewport(), Qt::LeftButton, mod, r.center());
    };
    clickRow(a, Qt::NoModifier);
    clickRow(b, Qt::ControlModifier);
    QCOMPARE(session().selection(), (std::vector<int>{a, b}));
    inspector().trimTo->click();
    const edit::EditableLine ta = *session().lines().find(a);
    QVERIFY2(std::min((ta.p0 - onA).norm(), (ta.p1 - onA).norm()) < kTenthMm, "a, selected first, ends at b");
    QVERIFY(*session().lines().find(b) == lb);
  }

  // Split, Merge, Snap ends and Trim to plane by their buttons, each one undo step.
  void splitMergeSnapAndTrimToPlaneByTheirButtons() {
    const auto [a, b] = addCrossingLines();
    const edit::EditableLine la = *session().lines().find(a);
    clickLine(a);
    const int steps = session().undoStack()->count();
    QVERIFY(inspector().split->isEnabled());
    inspector().split->click();  // no point picked: at the middle
    QVERIFY(!session().lines().find(a));
    QCOMPARE(session().undoStack()->count(), steps + 1);
    const int h1 = edit::kHandUidBase + 2, h2 = edit::kHandUidBase + 3;
    const edit::EditableLine* s1 = session().lines().find(h1);
    const edit::EditableLine* s2 = session().lines().find(h2);
    QVERIFY(s1 && s2);
    QVERIFY((s1->p1 - 0.5 * (la.p0 + la.p1)).norm() < 1e-9);
    // Merge the two halves back: one line over the original's ends.
    session().setSelection({h1, h2});
    QVERIFY(inspector().merge->isEnabled());
    inspector().merge->click();
    const edit::EditableLine* m = session().lines().find(edit::kHandUidBase + 4);
    QVERIFY(m);
    QVERIFY((m->p0 - la.p0).norm() < 1e-9 && (m->p1 - la.p1).norm() < 1e-9);
    QCOMPARE(session().undoStack()->count(), steps + 2);
    // Not with a line that crosses it: refused, nothing changes, the reason in the status.
    session().setSelection({m->uid, b});
    const edit::LineSet before = session().lines();
    inspector().merge->click();
    QVERIFY(session().lines() == before);
    QCOMPARE(session().undoStack()->count(), steps + 2);

    // Snap ends: an end 4 mm from the detected corner moves onto the nearest target.
    QVERIFY(!session().result()->corners.empty());
    const Eigen::Vector3d corner = session().result()->corners.front().point;
    w().workbench()->edits()->apply([&](const edit::LineSet& s) {
      return edit::addLine(s, corner + Eigen::Vector3d(0.004, 0, 0), corner + Eigen::Vector3d(0.004, 0.1, 0.05));
    });
    const int snapUid = edit::kHandUidBase + 5;
    const edit::LineSet beforeSnap = session().lines();
    std::vector<Eigen::Vector3d> corners;
    for (const auto& c : session().result()->corners) corners.push_back(c.point);
    const edit::LineEdit expected = edit::snapEnds(beforeSnap, snapUid, corners, 0.01);
    edit::LineSet want = beforeSnap;
    expected.apply(want);
    session().setSelection({snapUid});
    QVERIFY(inspector().snap->isEnabled());
    inspector().snap->click();
    const edit::EditableLine* snapped = session().lines().find(snapUid);
    QVERIFY(snapped && *snapped == *want.find(snapUid));
    QVERIFY((snapped->p0 - corner).norm() < 0.004);  // it moved towards the corner's targets
    session().undoStack()->undo();
    QVERIFY(session().lines() == beforeSnap);

    // Trim to plane: the nearer end onto the chosen plane of the detection.
    session().setSelection({b});
    QVERIFY(inspector().trimToPlane->isEnabled());
    // A plane the line crosses steeply (not the table it lies on).
    const edit::EditableLine lineB = *session().lines().find(b);
    const Eigen::Vector3d dirB = (lineB.p1 - lineB.p0).normalized();
    const edges::PlaneModel* model = nullptr;
    for (int i = 0; i < inspector().plane->count() && !model; ++i)
      for (const auto& p : session().result()->planes)
        if (p.id == inspector().plane->itemData(i).toInt() && std::abs(p.model.normal.dot(dirB)) > 0.3) {
          inspector().plane->setCurrentIndex(i);
          model = &p.model;
        }
    QVERIFY(model);
    inspector().trimToPlane->click();
    const edit::EditableLine* tp = session().lines().find(b);
    QVERIFY(std::min(std::abs(model->signedDistance(tp->p0)), std::abs(model->signedDistance(tp->p1))) < 1e-9);
  }

  // Edit > Add line: two clicks on the cloud; Ctrl+Shift+drag selects the lines inside the box.
  void addByTwoPicksAndBoxSelect() {
    const std::size_t count = session().lines().size();
    w().findChild<QAction*>("actionAddLine")->trigger();
    QVERIFY(view().addingLine());
    const QPoint p = tablePixelNear(QPoint(view().width() / 4, view().height() * 4 / 5));
    const QPoint q = tablePixelNear(QPoint(view().width() * 3 / 4, view().height() * 4 / 5));
    QTest::mouseClick(view().vtkWidget(), Qt::LeftButton, {}, p);
    QTest::mouseClick(view().vtkWidget(), Qt::LeftButton, {}, q);
    QApplication::processEvents();
    QCOMPARE(session().lines().size(), count + 1);
    const edit::EditableLine* h = session().lines().find(edit::kHandUidBase);
    QVERIFY(h && h->source == edit::LineSource::Hand);
    QVERIFY((view().screenPosition(h->p0) - p).manhattanLength() < 8);
    QVERIFY((view().screenPosition(h->p1) - q).manhattanLength() < 8);
    QVERIFY2(w().statusText().contains("drawn"), qPrintable(w().statusText()));  // the prompt is gone
    // On the flat floor plate it has no planes: the lines table says "drawn", not "convex".
    QTableView* table = w().linesPanel()->table();
    QString kind;
    for (int r = 0; r < table->model()->rowCount(); ++r)
      if (table->model()->index(r, 0).data(LinesModel::UidRole).toInt() == h->uid)
        kind = table->model()->index(r, LinesModel::Type).data().toString();
    QCOMPARE(kind, QString("drawn"));
    // The whole view boxed with Ctrl+Shift (Alt+drag moves the window on most desktops): every line selected.
    dragInView(QPoint(2, 2), QPoint(view().width() - 3, view().height() - 3), Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(session().selection().size(), session().lines().size());
    // The left half only: the box replaces the selection.
    session().setSelection({});
    dragInView(QPoint(2, 2), QPoint(view().width() / 2, view().height() - 3), Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(session().selection().size() < session().lines().size());
  }

  // The pass-through box: typed limits, the kept count is the engine's, Apply re-runs.
  void passThroughBoxKeepsWhatTheEngineKeeps() {
    w().findChild<QAction*>("actionPassThroughBox")->trigger();
    QApplication::processEvents();
    Ui::PassThroughPanel& box = *w().passThroughPanel()->ui();
    const Eigen::AlignedBox3d cloud = view().cloudBounds();
    box.zMax->setValue((cloud.min().z() + 0.6 * cloud.sizes().z()));
    box.xMin->setValue((cloud.min().x() + 0.15 * cloud.sizes().x()));
    QApplication::processEvents();
    const PassThroughParams limits = w().passThroughPanel()->params();
    const auto kept = edges::passThrough(*session().cloud(), limits, session().cloud()->sensor_origin.cast<double>());
    QVERIFY2(box.kept->text().startsWith(QString("Kept: %1 of").arg(kept.size())), qPrintable(box.kept->text()));
    const auto before = session().result();
    box.apply->click();
    waitIdle(w());
    QVERIFY(session().result() != before);
    QCOMPARE(session().config().edges.passthrough.z.max, limits.z.max);
    QCOMPARE(session().result()->kept_points, kept.size());
    QVERIFY(session().undoStack()->undoText().startsWith("Change passthrough"));
    // In metres as the parameters, and short: no "0.5983999999999999" from a mm-to-m division.
    QVERIFY2(!session().undoStack()->undoText().contains("9999") && !session().undoStack()->undoText().contains("0000"),
             qPrintable(session().undoStack()->undoText()));
    QVERIFY(box.zMax->suffix() == " m");
    session().undoStack()->undo();
    QCOMPARE(session().result(), before);
  }

  // An edited seam keeps its edit when a parameter change re-detects the seams.
  void editsSurviveAParameterChange() {
    const int uid = session().lines().lines()[0].uid;
    w().workbench()->edits()->apply([&](const edit::LineSet& s) { return edit::translate(s, {uid}, {0, 0, 0.003}); });
    const edit::EditableLine edited = *session().lines().find(uid);
    const int gone = session().lines().lines()[1].uid;
    w().workbench()->edits()->apply([&](const edit::LineSet& s) { return edit::remove(s, {gone}); });
    auto* spin = w().parametersPanel()->editor("lines.max_gap")->findChild<QuantityEdit*>();
    spin->setValue(0.02);
    waitIdle(w());
    QVERIFY(session().undoStack()->undoText().startsWith("Change lines.max_gap"));
    const edit::EditableLine* after = session().lines().find(uid);
    QVERIFY(after && after->edited);
    QCOMPARE(after->p0, edited.p0);
    QCOMPARE(after->p1, edited.p1);
    QCOMPARE(session().lines().find(gone), nullptr);
  }
};

SEAMLINE_GUI_TEST_MAIN(EditingTest)
#include "test_editing.moc"
