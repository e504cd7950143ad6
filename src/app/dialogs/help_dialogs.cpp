#include "app/dialogs/help_dialogs.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHeaderView>
#include <QMenu>
#include <QMenuBar>
#include <QTableWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "core/build_info.h"

namespace seamline::app {

QString userGuidePath() {
  const std::string data = installedDataDir();  // <prefix>/share/seamline
  if (!data.empty()) {
    const QString installed = QString::fromStdString(data) + "/../doc/seamline/docs/user-guide.md";
    return QFileInfo(installed).isFile() ? QFileInfo(installed).canonicalFilePath() : QString();
  }
#ifdef SEAMLINE_SOURCE_DOCS  // run from a build folder
  const QString source = QStringLiteral(SEAMLINE_SOURCE_DOCS "/user-guide.md");
  if (QFileInfo(source).isFile()) return source;
#endif
  return {};
}

UserGuideDialog::UserGuideDialog(QWidget* parent) : QDialog(parent), browser_(new QTextBrowser(this)) {
  setWindowTitle(tr("Seamline user guide"));
  setObjectName("userGuideDialog");
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(browser_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  browser_->setOpenExternalLinks(true);
  const QString path = userGuidePath();
  if (path.isEmpty())
    browser_->setPlainText(
        tr("The user guide is not installed (docs/user-guide.md of the source, or "
           "share/doc/seamline/docs/user-guide.md of the package)."));
  else
    browser_->setSource(QUrl::fromLocalFile(path), QTextDocument::MarkdownResource);  // pictures beside it
  resize(900, 700);
}

namespace {
// Where an action is in the menus ("Edit > Split"), or its own text outside them.
void collect(QMenu* menu, const QString& path, QList<QPair<QString, QAction*>>& out) {
  for (QAction* a : menu->actions()) {
    if (a->menu()) {
      collect(a->menu(), path + " > " + a->menu()->title().remove('&'), out);
      continue;
    }
    if (!a->isSeparator() && !a->shortcuts().isEmpty()) out.append({path, a});
  }
}
}  // namespace

KeyboardDialog::KeyboardDialog(QWidget* window, QWidget* parent) : QDialog(parent), table_(new QTableWidget(this)) {
  setWindowTitle(tr("Keyboard shortcuts"));
  setObjectName("keyboardDialog");
  QList<QPair<QString, QAction*>> actions;
  if (auto* bar = window->findChild<QMenuBar*>())
    for (QAction* m : bar->actions())
      if (m->menu()) collect(m->menu(), m->menu()->title().remove('&'), actions);
  // Actions with keys outside the menus (tools' own, the view's).
  for (QAction* a : window->findChildren<QAction*>()) {
    bool listed = false;
    for (const auto& p : actions) listed = listed || p.second == a;
    if (!listed && !a->shortcuts().isEmpty()) actions.append({tr("Window"), a});
  }
  table_->setColumnCount(3);
  table_->setHorizontalHeaderLabels({tr("Keys"), tr("What"), tr("Menu")});
  table_->setRowCount(actions.size());
  for (int r = 0; r < actions.size(); ++r) {
    QStringList keys;
    for (const QKeySequence& k : actions[r].second->shortcuts()) keys << k.toString(QKeySequence::NativeText);
    const QString what = actions[r].second->text().remove('&').remove("...");
    const QString cells[] = {keys.join(", "), what, actions[r].first};
    for (int c = 0; c < 3; ++c) table_->setItem(r, c, new QTableWidgetItem(cells[c]));
  }
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(620, 640);
}

}  // namespace seamline::app
