#pragma once
// What the workbench's jobs tell the operator, in one place: log lines, errors
// the window shows without blocking, short notes for the status bar. The log
// panel and the window listen; the jobs and tools only speak.
#include <QObject>
#include <QString>

namespace seamline::app {

enum class LogLevel { Info, Warning, Error };

class Notices : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  void info(const QString& text) { emit logMessage(LogLevel::Info, text); }
  void warning(const QString& text) { emit logMessage(LogLevel::Warning, text); }
  // A file written: logged, and in the status bar (over an earlier failure's text).
  void done(const QString& text) {
    emit logMessage(LogLevel::Info, text);
    emit status(text);
  }

 signals:
  void logMessage(seamline::app::LogLevel level, const QString& text);
  // A failure the operator must see (the window shows it without blocking).
  void error(const QString& title, const QString& message);
  // A short note for the status bar (a tool that did not apply, ...).
  void status(const QString& text);
};

}  // namespace seamline::app
