#include "app/tools/jobs_tool.h"

#include <QAction>
#include <QMainWindow>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>

#include "app/workbench.h"

namespace seamline::app {

JobsTool::JobsTool(const ToolContext& context) : WorkbenchTool(context) {
  cancel_ = makeAction("actionCancel", tr("&Cancel"), "Esc", ":/icons/cancel.svg",
                       tr("Stop the running work; the previous result stays"));
  cancel_->setEnabled(false);
  connect(cancel_, &QAction::triggered, workbench(), &Workbench::cancel);
  progress_ = new QProgressBar(window());
  progress_->setRange(0, 1000);
  progress_->setMinimumWidth(220);
  progress_->setMaximumWidth(320);
  progress_->setTextVisible(true);
  progress_->hide();
  button_ = new QToolButton(window());
  button_->setDefaultAction(cancel_);
  button_->hide();
  window()->statusBar()->addPermanentWidget(progress_);
  window()->statusBar()->addPermanentWidget(button_);
  JobGate* gate = workbench()->jobs();
  Notices* notices = workbench()->notices();
  connect(gate, &JobGate::started, this, [this, notices](JobKind, const QString& title) {
    progress_->setValue(0);
    progress_->setFormat(title + " %p%");
    progress_->show();
    button_->show();
    cancel_->setEnabled(true);
    emit notices->status(title + "...");
  });
  connect(gate, &JobGate::progressChanged, this, [this](double f, const QString& stage) {
    progress_->setValue(static_cast<int>(f * 1000));
    progress_->setToolTip(stage);
  });
  connect(gate, &JobGate::finished, this, [this, notices](JobKind, const QString& title, const JobOutcome& outcome) {
    progress_->hide();
    button_->hide();
    cancel_->setEnabled(false);
    switch (outcome.status) {
      case JobOutcome::Status::Done:
        emit notices->status(tr("%1: done in %2 ms").arg(title).arg(outcome.ms, 0, 'f', 0));
        break;
      case JobOutcome::Status::Cancelled: emit notices->status(tr("%1: cancelled").arg(title)); break;
      case JobOutcome::Status::Failed: emit notices->status(tr("%1: failed (see the log)").arg(title)); break;
    }
  });
}

QList<ToolAction> JobsTool::actions() { return {{cancel_, MenuId::Detect, 11, 21}}; }

}  // namespace seamline::app
