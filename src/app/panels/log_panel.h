#pragma once
// What the engine and the workbench reported: files loaded, planes and lines
// found, timings per stage, warnings, errors.
#include <QWidget>

#include "app/jobs/notices.h"

class QPlainTextEdit;

namespace seamline::app {

class LogPanel : public QWidget {
  Q_OBJECT
 public:
  explicit LogPanel(QWidget* parent = nullptr);
  QString text() const;

 public slots:
  void append(seamline::app::LogLevel level, const QString& text);

 private:
  QPlainTextEdit* view_;
};

}  // namespace seamline::app
