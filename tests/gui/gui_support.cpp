#include "gui/gui_support.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QAbstractButton>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <memory>

#include "app/sanitizer_gl.h"
#include "app/workbench.h"

namespace seamline::testing {

namespace {
QTemporaryDir& scratch() {
  static QTemporaryDir dir;
  return dir;
}
}  // namespace

QString sourcePath(const QString& relative) { return QDir(SEAMLINE_SOURCE_DIR).filePath(relative); }
QString tempPath(const QString& name) { return scratch().filePath(name); }

std::unique_ptr<app::MainWindow> showMainWindow() {
  auto window = std::make_unique<app::MainWindow>();
  window->resize(1400, 900);
  window->show();
  if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
  return window;
}

void closeMainWindow(std::unique_ptr<app::MainWindow>& window) {
  if (!window) return;
  window->workbench()->session()->markSaved();
  window.reset();
}

void waitIdle(app::MainWindow& window, int timeout_ms) {
  QElapsedTimer clock;
  clock.start();
  // A parameter edit waits in a timer before its job starts: wait for both.
  QTest::qWait(20);
  while (!window.workbench()->idle() && clock.elapsed() < timeout_ms) QTest::qWait(10);
  QApplication::processEvents();
}

void answerNextFileDialog(const QString& path) {
  // Owned by the application, deleted once it has answered.
  auto* timer = new QTimer(qApp);
  timer->setInterval(20);
  // The dialog it answered: accepted again until it closes (a dialog still
  // listing its folder may not take the first accept), and no later dialog is
  // answered with this path.
  struct State {
    bool seen = false;
    QPointer<QFileDialog> dialog;
  };
  auto state = std::make_shared<State>();
  QObject::connect(timer, &QTimer::timeout, [timer, path, state] {
    auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
    if (state->seen && (state->dialog.isNull() || dialog != state->dialog)) {
      timer->stop();
      timer->deleteLater();
      return;
    }
    if (!dialog) return;
    state->seen = true;
    state->dialog = dialog;
    dialog->selectFile(path);
    // selectFile leaves the name field alone while it has the keyboard focus,
    // which the dialog gets whenever the window manager activated it before
    // this tick: the dialog then kept "accepting" its folder. The field takes
    // an absolute path.
    if (path.isEmpty()) {
      dialog->reject();  // the operator cancels it
      return;
    }
    if (auto* name = dialog->findChild<QLineEdit*>("fileNameEdit")) name->setText(path);
    QMetaObject::invokeMethod(dialog, "accept");  // protected in QFileDialog, a slot all the same
  });
  timer->start();
}

void answerNextMessageBox(const QString& object_name, int button, QString* text) {
  // Owned by the application, deleted once it has answered.
  auto* timer = new QTimer(qApp);
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, [timer, object_name, button, text] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || box->objectName() != object_name) return;
    timer->stop();
    timer->deleteLater();
    if (text) *text = box->text();
    box->button(static_cast<QMessageBox::StandardButton>(button))->click();
  });
  timer->start();
}

QMessageBox* visibleMessageBox(const QString& object_name) {
  for (QWidget* w : QApplication::topLevelWidgets())
    if (auto* box = qobject_cast<QMessageBox*>(w))
      if (box->isVisible() && box->objectName() == object_name) return box;
  return nullptr;
}

int runGuiTest(int argc, char** argv, const std::function<int(int, char**)>& run) {
  app::keepGlDriverLoadedForLeakChecks();  // the leak checks of the asan preset
  // The tests' settings (recent files, last folders, recovery files) stay out of
  // the user's; a test that starts itself as a child passes its folder on.
  QTemporaryDir config;
  if (!qEnvironmentVariableIsSet("SEAMLINE_TEST_CONFIG_HOME"))
    qputenv("SEAMLINE_TEST_CONFIG_HOME", config.path().toUtf8());
  qputenv("XDG_CONFIG_HOME", qgetenv("SEAMLINE_TEST_CONFIG_HOME"));
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SeamlineTests");
  QApplication::setApplicationName("SeamlineTests");
  // A modal dialog nobody answers would hang the test until ctest's timeout:
  // after 30 s it is closed with a warning, and the test fails where it waited.
  QTimer watchdog;
  QPointer<QWidget> modal;
  QElapsedTimer since;
  since.start();
  QObject::connect(&watchdog, &QTimer::timeout, [&] {
    QWidget* now = QApplication::activeModalWidget();
    if (now != modal.data()) {
      modal = now;
      since.restart();
      return;
    }
    if (now && since.elapsed() > 30000) {
      qWarning("gui test: closing the modal '%s' (%s) left open for 30 s", qPrintable(now->objectName()),
               now->metaObject()->className());
      if (auto* dialog = qobject_cast<QDialog*>(now))
        dialog->reject();
      else
        now->close();
      since.restart();
    }
  });
  watchdog.start(1000);
  return run(argc, argv);
}

ProgramRun runProgram(const QString& name, const QStringList& args) {
  QProcess p;
  p.start(QString(SEAMLINE_BINARY_DIR) + "/bin/" + name, args);
  ProgramRun r;
  if (!p.waitForFinished(120000)) {
    p.kill();
    p.waitForFinished();
    r.err = "did not finish";
    return r;
  }
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : 128;
  r.out = QString::fromLocal8Bit(p.readAllStandardOutput());
  r.err = QString::fromLocal8Bit(p.readAllStandardError());
  return r;
}

QByteArray fileBytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("(unreadable)");
}

}  // namespace seamline::testing
