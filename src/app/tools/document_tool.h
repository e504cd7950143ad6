#pragma once
// The document's files in the window: File > Open cloud, Open session, Recent
// files, Save, Save as, Quit; clouds dropped on the window; the unsaved-changes
// question (asked once a new document has loaded, before it replaces this one);
// a millimetre cloud's scale and a session's missing cloud asked for; the
// autosave and the offer to restore it after a crash.
#include <QStringList>

#include <memory>

#include "app/tools/workbench_tool.h"

class QMenu;

namespace seamline::app {

class Autosave;

class DocumentTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit DocumentTool(const ToolContext& context);
  ~DocumentTool() override;
  QList<ToolAction> actions() override { return actions_; }

  Autosave* autosave() { return autosave_.get(); }
  // Clouds, or one session file, as the command line and a drop give them.
  void openPaths(const QStringList& paths);
  // Asks to save unsaved changes; false when the operator cancels.
  bool maybeSave();
  bool saveSessionAs();
  // After a crash: offers the newest recovery file of a process that is gone (a
  // question box); true when one was opened. The others are removed when refused.
  bool offerRecovery();
  // Questions are asked (off for --screenshot: a millimetre cloud is refused, as
  // on the command line).
  void setInteractive(bool on) { interactive_ = on; }

 private:
  void createActions();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void updateActions();
  bool askScale(const QString& why);
  QString locate(const QString& missing);

  QList<ToolAction> actions_;
  QAction *save_ = nullptr, *save_as_ = nullptr;
  QMenu* recent_ = nullptr;
  std::unique_ptr<Autosave> autosave_;
  bool interactive_ = true;
};

}  // namespace seamline::app
