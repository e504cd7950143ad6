#pragma once
// Help > User guide and Help > Keyboard shortcuts. The guide is the installed
// docs/user-guide.md (share/doc/seamline/docs of the .deb; the source tree's when
// run from a build folder), shown with its pictures. The shortcut list is built
// from the window's actions, so it cannot drift from what the keys do.
#include <QDialog>
#include <QString>

class QTableWidget;
class QTextBrowser;

namespace seamline::app {

// The user guide's file, or empty when neither the installed one nor the source
// tree's is there.
QString userGuidePath();

class UserGuideDialog : public QDialog {
  Q_OBJECT
 public:
  explicit UserGuideDialog(QWidget* parent = nullptr);
  QTextBrowser* browser() const { return browser_; }

 private:
  QTextBrowser* browser_;
};

class KeyboardDialog : public QDialog {
  Q_OBJECT
 public:
  // Every action of `window` (its menus and tools) that has a key, by menu.
  explicit KeyboardDialog(QWidget* window, QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }

 private:
  QTableWidget* table_;
};

}  // namespace seamline::app
