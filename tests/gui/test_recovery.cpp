// Autosave and recovery (issue 9): this test starts itself as a child workbench,
// which opens the sample, edits lines through the real widgets and waits for the
// autosave; the test kills it (SIGKILL, as a crash would), then a fresh window
// offers the recovery file, restores it, and has the child's lines exactly.
#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QTest>

#include <csignal>
#include <cstdio>
#include <set>
#include <tuple>

#include "app/autosave.h"
#include "app/panels/inspector_panel.h"
#include "app/tools/document_tool.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"
#include "edit/line_ops.h"
#include "gui/gui_support.h"
#include "ui_inspector_panel.h"

using namespace seamline;
using namespace seamline::app;
using seamline::testing::sourcePath;
using seamline::testing::waitIdle;

namespace {

// The lines as text: both ends of each, exactly (%.17g), sorted (uids may differ after a restore).
QStringList describe(const edit::LineSet& lines) {
  QStringList out;
  for (const auto& l : lines.lines()) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g %.17g %.17g %.17g kept=%d hand=%d", l.p0.x(), l.p0.y(), l.p0.z(),
                  l.p1.x(), l.p1.y(), l.p1.z(), l.kept ? 1 : 0, l.source == edit::LineSource::Hand ? 1 : 0);
    out << buf;
  }
  out.sort();
  return out;
}

// The child: edits through the widgets, then waits to be killed.
int runChild() {
  MainWindow window;
  window.resize(1400, 900);
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return 2;
  window.documents()->autosave()->setIntervals(60000, 300);
  Workbench* w = window.workbench();
  w->documents()->openClouds({sourcePath("data/samples/corner_kinect.pcd")});
  waitIdle(window);
  w->detection()->detect();
  waitIdle(window);
  Session* s = w->session();
  if (!s->result()) return 3;
  window.view()->renderFull();
  // Select the first line by its pixel and move it by typed values.
  const edit::EditableLine first = s->lines().lines()[0];
  QTest::mouseClick(window.view()->vtkWidget(), Qt::LeftButton, {},
                    window.view()->screenPosition(first.p0 + (first.p1 - first.p0) / 3.0));
  QApplication::processEvents();
  if (s->selection() != std::vector<int>{first.uid}) return 4;
  window.inspector()->ui()->dz->setValue(4.0);
  window.inspector()->ui()->moveBy->click();
  // Delete another, drop a third from the kept lines, draw one by hand.
  const int second = s->lines().lines()[1].uid;
  w->edits()->apply([&](const edit::LineSet& l) { return edit::remove(l, {second}); });
  w->edits()->setKept({s->lines().lines()[1].uid}, false);
  w->edits()->apply([&](const edit::LineSet& l) { return edit::addLine(l, {0.1, 0, 0.8}, {0.15, 0.02, 0.8}); });
  bool saved = false;
  QObject::connect(window.documents()->autosave(), &Autosave::saved, [&] { saved = true; });
  QElapsedTimer clock;
  clock.start();
  while (!saved && clock.elapsed() < 20000) QTest::qWait(50);
  if (!saved) return 5;
  for (const QString& line : describe(s->lines())) std::printf("LINE %s\n", qPrintable(line));
  std::printf("READY %s\n", qPrintable(window.documents()->autosave()->path()));
  std::fflush(stdout);
  for (;;) QTest::qWait(1000);  // until killed
}

}  // namespace

class RecoveryTest : public QObject {
  Q_OBJECT

 private slots:
  void killedWorkbenchIsOfferedAndRestored() {
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SEAMLINE_RECOVERY_CHILD", "1");
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(), QStringList());
    QVERIFY(child.waitForStarted());
    QStringList expected;
    QString recoveryFile;
    QElapsedTimer clock;
    clock.start();
    QByteArray pending;
    while (recoveryFile.isEmpty() && clock.elapsed() < 120000) {
      if (!child.waitForReadyRead(500) && child.state() != QProcess::Running) break;
      pending += child.readAllStandardOutput();
      while (pending.contains('\n')) {
        const int nl = pending.indexOf('\n');
        const QString line = QString::fromUtf8(pending.left(nl));
        pending.remove(0, nl + 1);
        if (line.startsWith("LINE ")) expected << line.mid(5);
        if (line.startsWith("READY ")) recoveryFile = line.mid(6);
      }
    }
    QVERIFY2(!recoveryFile.isEmpty(),
             qPrintable("the child did not get ready: exit " + QString::number(child.exitCode()) + " " +
                        child.readAllStandardError()));
    QVERIFY(QFile::exists(recoveryFile));
    // Where the user guide says: beside the settings, in the configuration folder's recovery/.
    QCOMPARE(
        QFileInfo(recoveryFile).absolutePath(),
        QDir(qEnvironmentVariable("XDG_CONFIG_HOME")).filePath(QCoreApplication::organizationName() + "/recovery"));
    // A crash: no destructor runs, the recovery file stays.
    ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
    QVERIFY(child.waitForFinished(10000));
    QVERIFY(QFile::exists(recoveryFile));
    QVERIFY(Autosave::orphans().contains(recoveryFile));

    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString question;
    seamline::testing::answerNextMessageBox("recoveryBox", QMessageBox::Yes, &question);
    QVERIFY(window.documents()->offerRecovery());
    QVERIFY(question.contains("did not close properly"));
    waitIdle(window);
    Session* s = window.workbench()->session();
    QVERIFY2(s->result(), qPrintable(window.lastError()));
    QCOMPARE(describe(s->lines()), expected);
    QVERIFY(s->isModified());  // restored work is unsaved until saved
    QVERIFY(window.windowTitle().contains("*"));
    QVERIFY(!QFile::exists(recoveryFile));
    s->markSaved();
  }

  // Refusing the offer removes the file; a clean exit leaves none.
  void refusedOfferAndCleanExit() {
    QString ownFile;
    {
      MainWindow window;
      window.show();
      window.workbench()->documents()->openClouds({sourcePath("data/samples/tjoint_kinect.pcd")});
      waitIdle(window);
      QVERIFY(window.documents()->autosave()->saveNow());
      ownFile = window.documents()->autosave()->path();
      QVERIFY(QFile::exists(ownFile));
      // Not an orphan: this process runs.
      QVERIFY(!Autosave::orphans().contains(ownFile));
      window.workbench()->session()->markSaved();  // saving removes it too
      QVERIFY(!QFile::exists(ownFile));
      window.workbench()->session()->markModified();
      QVERIFY(window.documents()->autosave()->saveNow());
    }
    QVERIFY2(!QFile::exists(ownFile), "a clean exit removes the recovery file");

    // A stale file of a process that is gone (pid 2^22 + 1: above Linux's default pid_max).
    QDir().mkpath(Autosave::folder());
    const QString stale = QDir(Autosave::folder()).filePath("recovery-4194305.seamline");
    QVERIFY(QFile::copy(sourcePath("tests/gui/data/empty.seamline"), stale) || QFile::exists(stale));
    QVERIFY(Autosave::orphans().contains(stale));
    MainWindow window;
    window.show();
    seamline::testing::answerNextMessageBox("recoveryBox", QMessageBox::No);
    QVERIFY(!window.documents()->offerRecovery());
    QVERIFY(!QFile::exists(stale));
  }
};

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsSet("SEAMLINE_RECOVERY_CHILD"))
    return seamline::testing::runGuiTest(argc, argv, [](int, char**) { return runChild(); });
  return seamline::testing::runGuiTest(argc, argv, [](int c, char** v) {
    RecoveryTest test;
    return QTest::qExec(&test, c, v);
  });
}
#include "test_recovery.moc"
