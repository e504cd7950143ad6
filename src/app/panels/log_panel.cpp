#include "app/panels/log_panel.h"

#include <QDateTime>
#include <QHBoxLayout>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace seamline::app {

LogPanel::LogPanel(QWidget* parent) : QWidget(parent), view_(new QPlainTextEdit(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  view_->setReadOnly(true);
  view_->setMaximumBlockCount(5000);
  view_->setLineWrapMode(QPlainTextEdit::WidgetWidth);
  layout->addWidget(view_);
  auto* buttons = new QHBoxLayout;
  buttons->addStretch(1);
  auto* clear = new QPushButton(tr("Clear"), this);
  buttons->addWidget(clear);
  layout->addLayout(buttons);
  connect(clear, &QPushButton::clicked, view_, &QPlainTextEdit::clear);
}

QString LogPanel::text() const { return view_->toPlainText(); }

void LogPanel::append(LogLevel level, const QString& text) {
  const QString time = QDateTime::currentDateTime().toString("HH:mm:ss");
  const char* colour = level == LogLevel::Error ? "#c0392b" : (level == LogLevel::Warning ? "#b7950b" : "");
  const QString prefix =
      level == LogLevel::Error ? tr("error: ") : (level == LogLevel::Warning ? tr("warning: ") : QString());
  const QString body = (time + "  " + prefix + text).toHtmlEscaped();
  view_->appendHtml(*colour ? QString("<span style=\"color:%1\">%2</span>").arg(colour, body) : body);
}

}  // namespace seamline::app
