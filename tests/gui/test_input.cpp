// The keyboard and the wheel as an operator uses them (QtTest, under xvfb-run):
// the wheel over a panel scrolls it and edits nothing unless a field has the
// focus; Ctrl+Z and Ctrl+Shift+Z reach the history from a field whose edit is
// committed; a typed parameter applies on Enter, then re-runs after the pause.
#include <QtTest/qtestspontaneevent.h>
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QMenu>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QTableWidget>
#include <QTest>
#include <QTextBrowser>
#include <QUndoStack>
#include <QWheelEvent>

#include <memory>

#include "app/dialogs/help_dialogs.h"
#include "app/panels/inspector_panel.h"
#include "app/panels/param_editor.h"
#include "app/panels/parameters_panel.h"
#include "app/panels/quantity_edit.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "gui/gui_support.h"
#include "ui_inspector_panel.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::sourcePath;
using seamline::testing::waitIdle;

namespace {
// A notch of the wheel as the window system delivers it (spontaneous: the
// application gives the focus by policy and passes it on to the parents).
void wheelOver(QWidget* w, int notches) {
  const QPoint at = w->rect().center();
  QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, 120 * notches), Qt::NoButton, Qt::NoModifier,
                Qt::NoScrollPhase, false);
  QSpontaneKeyEvent::setSpontaneous(&e);
  qApp->notify(w, &e);  // not sendEvent: it makes every event non-spontaneous
  QApplication::processEvents();
}

QScrollArea* scrollAreaOf(QWidget* w) {
  for (QWidget* p = w->parentWidget(); p; p = p->parentWidget())
    if (auto* s = qobject_cast<QScrollArea*>(p)) return s;
  return nullptr;
}
}  // namespace

class InputTest : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;
  MainWindow& w() { return *window_; }
  Session& session() { return *w().workbench()->session(); }
  Ui::InspectorPanel& inspector() { return *w().inspector()->ui(); }

 private slots:
  void init() {
    window_ = seamline::testing::showMainWindow();
    QVERIFY(window_);
    // Keys and focus need the active window (Xvfb has no window manager to give it).
    QApplication::setActiveWindow(window_.get());
    QCOMPARE(QApplication::activeWindow(), window_.get());
    w().workbench()->documents()->openClouds({sourcePath("data/samples/corner_kinect.pcd")});
    waitIdle(w());
    w().workbench()->detection()->detect();
    waitIdle(w());
    QVERIFY(session().result());
    session().setSelection({session().lines().lines()[0].uid});
    QApplication::processEvents();
  }

  void cleanup() { seamline::testing::closeMainWindow(window_); }

  // Scrolling over the inspector moved a line end 1 mm a notch; over the
  // parameters it changed a value and re-detected. Now the panel scrolls.
  void wheelOverThePanelsScrollsThemAndEditsNothing() {
    const edit::LineSet lines = session().lines();
    const int steps = session().undoStack()->count();
    QScrollArea* scroll = scrollAreaOf(inspector().startX);
    QVERIFY(scroll);
    scroll->widget()->setMinimumHeight(scroll->viewport()->height() + 400);  // something to scroll, whatever the font
    QApplication::processEvents();
    const int top = scroll->verticalScrollBar()->value();
    wheelOver(inspector().startX, -3);
    QVERIFY(session().lines() == lines);
    QCOMPARE(session().undoStack()->count(), steps);
    QVERIFY(!inspector().startX->hasFocus());
    QVERIFY2(scroll->verticalScrollBar()->value() > top,
             qPrintable(QString("the inspector scrolled instead: %1 -> %2 of %3")
                            .arg(top)
                            .arg(scroll->verticalScrollBar()->value())
                            .arg(scroll->verticalScrollBar()->maximum())));
    // The parameters: no change waits, the config is the session's.
    auto* spin = w().parametersPanel()->editor("lines.min_length")->findChild<QuantityEdit*>();
    QVERIFY(spin);
    const double before = spin->quantity();
    wheelOver(spin, 2);
    QCOMPARE(spin->quantity(), before);
    QVERIFY(!w().workbench()->detection()->hasPendingConfig());
    // A field with the focus still takes the wheel: that is how to step it.
    inspector().startX->setFocus();
    wheelOver(inspector().startX, 1);
    QVERIFY(!(session().lines() == lines));
    QCOMPARE(session().undoStack()->count(), steps + 1);
  }

  // Redo had two bindings of the same key ("Ambiguous shortcut overload"), and
  // Ctrl+Z went to the field's own text history after every typed edit.
  void undoAndRedoKeysReachTheHistoryFromAField() {
    const edit::LineSet before = session().lines();
    QWidget* field = inspector().startX;
    field->setFocus();
    QTRY_VERIFY(field->hasFocus());
    QTest::keyClick(field, Qt::Key_A, Qt::ControlModifier);  // select the text, as a hand does
    QTest::keyClicks(field, "12.5");
    QTest::keyClick(field, Qt::Key_Return);
    QApplication::processEvents();
    const edit::LineSet moved = session().lines();
    QVERIFY(!(moved == before));
    QVERIFY(field->hasFocus());
    QTest::keyClick(field, Qt::Key_Z, Qt::ControlModifier);
    const auto state = [&] {
      return QString("field '%1', focus %2, undo index %3 of %4")
          .arg(inspector().startX->text())
          .arg(field->hasFocus())
          .arg(session().undoStack()->index())
          .arg(session().undoStack()->count());
    };
    QVERIFY2(session().lines() == before, qPrintable("Ctrl+Z in the committed field undoes the move: " + state()));
    QTest::keyClick(field, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY2(session().lines() == moved, qPrintable("Ctrl+Shift+Z redoes it: " + state()));
    // With nothing focused, the platform's Redo keys work too.
    session().undoStack()->undo();
    w().view()->setFocus();
    for (const QKeySequence& k : w().findChild<QAction*>("actionRedo")->shortcuts()) {
      QVERIFY(!k.isEmpty());
      QTest::keySequence(&w(), k);
      QVERIFY2(session().lines() == moved, qPrintable(k.toString()));
      session().undoStack()->undo();
    }
    // While a typed value is not committed, Ctrl+Z is the field's: the text edit goes back.
    field->setFocus();
    QTest::keyClick(field, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(field, "99");
    QTest::keyClick(field, Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(session().lines() == before);
    QVERIFY(!inspector().startX->text().startsWith("99"));
  }

  // Help: the user guide in a window, and the keys of every action; the guide's
  // keyboard table names every key the window has, and no key it does not have.
  void helpShowsTheGuideAndEveryKey() {
    w().findChild<QAction*>("actionUserGuide")->trigger();
    auto* guide = w().findChild<UserGuideDialog*>();
    QVERIFY(guide && guide->isVisible());
    QVERIFY2(guide->browser()->toPlainText().contains("The workbench: a session from open to export"),
             qPrintable(guide->browser()->toPlainText().left(200)));
    w().findChild<QAction*>("actionKeyboard")->trigger();
    auto* keys = w().findChild<KeyboardDialog*>();
    QVERIFY(keys && keys->isVisible());
    QStringList listed;
    for (int r = 0; r < keys->table()->rowCount(); ++r) listed << keys->table()->item(r, 0)->text().split(", ");
    QFile file(sourcePath("docs/user-guide.md"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    const QString table =
        text.mid(text.indexOf("## Keyboard"), text.indexOf("## Not in this version") - text.indexOf("## Keyboard"));
    QStringList documented;
    for (const QString& line : table.split('\n'))
      if (line.startsWith("| ") && !line.startsWith("| keys") && line.contains(" | "))
        for (const QString& k : line.mid(2, line.indexOf(" | ") - 2).split(", ")) documented << k.trimmed();
    for (const QString& k : listed)
      QVERIFY2(documented.contains(k), qPrintable("not in the guide's keyboard table: " + k));
    for (const QString& k : documented) {
      if (k.contains(' ') || k.contains('/')) continue;  // modifiers while dragging
      QVERIFY2(listed.contains(k), qPrintable("in the guide, but no action has it: " + k));
    }
    for (const char* k : {"Ctrl+Shift+X", "Ctrl+Shift+M", "Ctrl+Shift+T", "Ctrl+Shift+P", "Ctrl+Shift+N", "F1"})
      QVERIFY2(listed.contains(k), k);
    // Every line tool is in the Edit menu.
    QMenu* edit = w().findChild<QMenu*>("menuEdit");
    for (const char* name :
         {"actionSplit", "actionMerge", "actionTrimTo", "actionTrimBoth", "actionTrimToPlane", "actionSnapEnds"})
      QVERIFY2(edit->actions().contains(w().findChild<QAction*>(name)), name);
  }

  // The window's size and its docks' layout come back at the next start; the
  // first start takes most of the screen.
  void workspaceIsRestoredAtTheNextStart() {
    seamline::testing::closeMainWindow(window_);
    auto first = std::make_unique<MainWindow>();
    first->restoreWorkspace();
    const QRect screen = QGuiApplication::primaryScreen()->availableGeometry();
    QVERIFY(first->width() >= screen.width() * 9 / 10 - 1);
    first->show();
    QVERIFY(QTest::qWaitForWindowExposed(first.get()));
    first->findChild<QDockWidget*>("logDock")->hide();
    first->resize(1300, 820);
    QApplication::processEvents();
    const QSize size = first->size();  // at least its minimum
    QVERIFY(size.height() == 820);
    first->close();  // saves the workspace
    auto second = std::make_unique<MainWindow>();
    second->restoreWorkspace();
    second->show();
    QVERIFY(QTest::qWaitForWindowExposed(second.get()));
    QCOMPARE(second->size(), size);
    QVERIFY(!second->findChild<QDockWidget*>("logDock")->isVisible());
    QVERIFY(second->findChild<QDockWidget*>("linesDock")->isVisible());
    second->close();
  }

  // A typed value takes effect on Enter (or when the field is left), and the
  // detection re-runs after the pause; waiting without Enter changes nothing.
  void aTypedParameterAppliesOnEnterThenReruns() {
    auto* spin = w().parametersPanel()->editor("lines.min_length")->findChild<QuantityEdit*>();
    QVERIFY(spin);
    const auto result = session().result();
    spin->setFocus();
    QTRY_VERIFY(spin->hasFocus());
    QTest::keyClick(spin, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(spin, "0.05");
    QTest::qWait(900);
    QVERIFY(!w().workbench()->detection()->hasPendingConfig());
    QCOMPARE(session().result(), result);
    QTest::keyClick(spin, Qt::Key_Return);
    QVERIFY(w().workbench()->detection()->hasPendingConfig());
    waitIdle(w());
    QVERIFY(session().result() != result);
    QCOMPARE(session().config().edges.lines.min_length, 0.05);
  }
};

SEAMLINE_GUI_TEST_MAIN(InputTest)
#include "test_input.moc"
