#pragma once
// Helpers for the QtTest GUI tests: a test main that sets up VTK's OpenGL
// format and private settings, waiting for jobs, answering modal dialogs.
#include <QApplication>
#include <QByteArray>
#include <QString>
#include <QStringList>
#include <QSurfaceFormat>

#include <functional>
#include <memory>

#include "app/main_window.h"

class QMessageBox;

namespace seamline::testing {

QString sourcePath(const QString& relative);  // a file of the source tree
QString tempPath(const QString& name);        // in a folder that lives as long as the test

// A main window at the size the tests and the baselines assume, shown and
// exposed; null when the display did not expose it.
std::unique_ptr<app::MainWindow> showMainWindow();
// Closes the window without the unsaved-changes question (the tests decide
// about unsaved changes themselves).
void closeMainWindow(std::unique_ptr<app::MainWindow>& window);

// Until no job runs and no re-run waits (the parameter pause included).
void waitIdle(app::MainWindow& window, int timeout_ms = 60000);

// The next modal file dialog (QFileDialog, from a static getOpenFileName...)
// gets `path` and is accepted; an empty `path` cancels it.
void answerNextFileDialog(const QString& path);
// The next modal message box named `object_name` gets `button` clicked; `text`
// receives its text.
void answerNextMessageBox(const QString& object_name, int button, QString* text = nullptr);
// A visible, non-modal message box named `object_name` (error boxes), or null.
QMessageBox* visibleMessageBox(const QString& object_name);

// One of the project's programs (`name` under the build's bin/) run with
// `args` for up to 2 minutes: its exit code (128 when it crashed, -1 and `err`
// "did not finish" when it did not end) and its output.
struct ProgramRun {
  int code = -1;
  QString out, err;
};
ProgramRun runProgram(const QString& name, const QStringList& args);
// A file's bytes, or "(unreadable)".
QByteArray fileBytes(const QString& path);

// Runs a QtTest object with a QApplication set up as the workbench's main does.
int runGuiTest(int argc, char** argv, const std::function<int(int, char**)>& run);

}  // namespace seamline::testing

#define SEAMLINE_GUI_TEST_MAIN(TestClass)                                  \
  int main(int argc, char** argv) {                                        \
    return seamline::testing::runGuiTest(argc, argv, [](int c, char** v) { \
      TestClass test;                                                      \
      return QTest::qExec(&test, c, v);                                    \
    });                                                                    \
  }
