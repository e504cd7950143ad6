#include "app/tools/document_tool.h"

#include <QAction>
#include <QDateTime>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>

#include "app/autosave.h"
#include "app/view/scene_view.h"
#include "app/workbench.h"

namespace seamline::app {

namespace {
const char* kRecent = "recentFiles";
constexpr int kMaxRecent = 8;
QString cloudFilter() { return QObject::tr("Point clouds (*.pcd *.ply *.xyz *.txt *.asc *.pts *.csv);;All files (*)"); }
QString sessionFilter() { return QObject::tr("Seamline sessions (*.seamline);;All files (*)"); }
}  // namespace

DocumentTool::DocumentTool(const ToolContext& context) : WorkbenchTool(context) {
  createActions();
  DocumentJobs* docs = workbench()->documents();
  docs->confirmReplace = [this] { return maybeSave(); };
  docs->confirmScale = [this](const QString& why) { return askScale(why); };
  docs->locateCloud = [this](const QString& missing) { return locate(missing); };
  connect(docs, &DocumentJobs::recentFileUsed, this, &DocumentTool::addRecentFile);
  autosave_ = std::make_unique<Autosave>(workbench());
  autosave_->beforeSave = [this] { workbench()->session()->setCamera(view()->cameraState()); };
  connect(workbench()->session(), &Session::cloudChanged, this, &DocumentTool::updateActions);
  rebuildRecentMenu();
  updateActions();
}

DocumentTool::~DocumentTool() = default;

void DocumentTool::createActions() {
  QAction* open = makeAction("actionOpenCloud", tr("&Open cloud..."), "Ctrl+O", ":/icons/open.svg",
                             tr("Open one or more clouds (PCD, PLY, XYZ); several are concatenated"));
  connect(open, &QAction::triggered, this, [this] {
    const QString folder = QSettings().value("open/lastFolder").toString();
    const QStringList files = QFileDialog::getOpenFileNames(window(), tr("Open clouds"), folder, cloudFilter());
    if (files.isEmpty()) return;
    QSettings().setValue("open/lastFolder", QFileInfo(files.front()).absolutePath());
    workbench()->documents()->openClouds(files);
  });
  QAction* openSession =
      makeAction("actionOpenSession", tr("Open &session..."), "Ctrl+Shift+O", {}, tr("Open a .seamline session"));
  connect(openSession, &QAction::triggered, this, [this] {
    const QString file = QFileDialog::getOpenFileName(window(), tr("Open session"),
                                                      QSettings().value("open/lastFolder").toString(), sessionFilter());
    if (!file.isEmpty()) workbench()->documents()->openSession(file);
  });
  recent_ = new QMenu(tr("Recent &files"), window());
  recent_->setObjectName("menuRecent");
  save_ = makeAction("actionSaveSession", tr("&Save session"), "Ctrl+S", ":/icons/save.svg",
                     tr("Save the session (clouds, parameters, lines, calibration, camera)"));
  connect(save_, &QAction::triggered, this, [this] {
    Session* s = workbench()->session();
    if (s->filePath().isEmpty()) {
      saveSessionAs();
    } else {
      s->setCamera(view()->cameraState());
      workbench()->documents()->saveSession(s->filePath());
    }
  });
  save_as_ = makeAction("actionSaveSessionAs", tr("Save session &as..."), "Ctrl+Shift+S", {},
                        tr("Save the session under a new name"));
  connect(save_as_, &QAction::triggered, this, &DocumentTool::saveSessionAs);
  QAction* quit = makeAction("actionQuit", tr("&Quit"), "Ctrl+Q");
  connect(quit, &QAction::triggered, window(), &QWidget::close);
  actions_ = {{open, MenuId::File, 10, 10},  {openSession, MenuId::File, 11}, {recent_->menuAction(), MenuId::File, 13},
              {save_, MenuId::File, 20, 12}, {save_as_, MenuId::File, 21},    {quit, MenuId::File, 90}};
}

void DocumentTool::updateActions() {
  const bool cloud = workbench()->session()->hasCloud();
  save_->setEnabled(cloud);
  save_as_->setEnabled(cloud);
}

void DocumentTool::openPaths(const QStringList& paths) {
  if (paths.size() == 1 && paths.front().endsWith(".seamline"))
    workbench()->documents()->openSession(paths.front());
  else
    workbench()->documents()->openClouds(paths);
}

bool DocumentTool::saveSessionAs() {
  Session* s = workbench()->session();
  QString start = s->filePath();
  if (start.isEmpty() && !s->sources().empty())
    start = QFileInfo(s->sources().front().path).absolutePath() + "/" +
            QFileInfo(s->sources().front().path).completeBaseName() + ".seamline";
  QString file = QFileDialog::getSaveFileName(window(), tr("Save session"), start, sessionFilter());
  if (file.isEmpty()) return false;
  if (!file.endsWith(".seamline")) file += ".seamline";
  s->setCamera(view()->cameraState());
  return workbench()->documents()->saveSession(file);
}

bool DocumentTool::maybeSave() {
  Session* s = workbench()->session();
  if (!s->isModified() || !s->hasCloud()) return true;
  QMessageBox box(QMessageBox::Question, tr("Unsaved changes"),
                  tr("The session %1 has unsaved changes. Save them?").arg(s->displayName()),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, window());
  box.setObjectName("unsavedBox");
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      if (!s->filePath().isEmpty()) {
        s->setCamera(view()->cameraState());
        return workbench()->documents()->saveSession(s->filePath());
      }
      return saveSessionAs();
    case QMessageBox::Discard: return true;
    default: return false;
  }
}

bool DocumentTool::askScale(const QString& why) {
  if (!interactive_) return false;
  QMessageBox box(QMessageBox::Question, tr("A cloud in millimetres?"),
                  tr("%1\n\nOpen it scaled by 0.001, in metres (as seamline-cli's --scale 0.001)?").arg(why),
                  QMessageBox::Yes | QMessageBox::Cancel, window());
  box.setObjectName("scaleBox");
  box.setButtonText(QMessageBox::Yes, tr("Open in metres"));
  return box.exec() == QMessageBox::Yes;
}

QString DocumentTool::locate(const QString& missing) {
  if (!interactive_) return {};
  const QString file = QFileDialog::getOpenFileName(
      window(), tr("Where is %1? (the session's cloud is not where it was)").arg(QFileInfo(missing).fileName()),
      QFileInfo(missing).absolutePath(), cloudFilter());
  return file;
}

bool DocumentTool::offerRecovery() {
  const QStringList files = Autosave::orphans();
  if (files.isEmpty()) return false;
  QMessageBox box(QMessageBox::Question, tr("Restore unsaved work?"),
                  tr("Seamline did not close properly. Its unsaved session from %1 can be restored.")
                      .arg(QFileInfo(files.front()).lastModified().toString("yyyy-MM-dd HH:mm:ss")),
                  QMessageBox::Yes | QMessageBox::No, window());
  box.setObjectName("recoveryBox");
  box.setButtonText(QMessageBox::Yes, tr("Restore"));
  box.setButtonText(QMessageBox::No, tr("Discard"));
  if (box.exec() != QMessageBox::Yes) {
    for (const QString& f : files) QFile::remove(f);
    return false;
  }
  const QString recovered = files.front();
  auto once = std::make_shared<QMetaObject::Connection>();
  *once = connect(workbench()->documents(), &DocumentJobs::opened, this, [this, recovered, once](bool ok) {
    disconnect(*once);
    if (!ok) return;
    QFile::remove(recovered);  // this process autosaves it again, under its own name
    emit workbench()->notices()->status(tr("Restored the unsaved session: save it to keep it"));
  });
  workbench()->documents()->openSession(recovered, true);
  return true;
}

void DocumentTool::addRecentFile(const QString& path) {
  QSettings settings;
  QStringList files = settings.value(kRecent).toStringList();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > kMaxRecent) files.removeLast();
  settings.setValue(kRecent, files);
  rebuildRecentMenu();
}

void DocumentTool::rebuildRecentMenu() {
  recent_->clear();
  const QStringList files = QSettings().value(kRecent).toStringList();
  for (const QString& f : files) {
    QAction* a = recent_->addAction(QFileInfo(f).fileName());
    a->setToolTip(f);
    a->setStatusTip(f);
    connect(a, &QAction::triggered, this, [this, f] { openPaths({f}); });
  }
  recent_->setEnabled(!files.isEmpty());
}

}  // namespace seamline::app
