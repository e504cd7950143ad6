#include "app/panels/path_box.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

#include "app/qt_text.h"
#include "app/seam_paths.h"
#include "app/workbench.h"

namespace seamline::app {

PathBox::PathBox(Workbench* workbench, QWidget* parent)
    : QGroupBox(tr("Selected paths"), parent), workbench_(workbench) {
  setObjectName("pathBox");
  auto* grid = new QGridLayout(this);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  grid->addWidget(summary_, 0, 0, 1, 3);
  trim_length_ = new QDoubleSpinBox(this);
  trim_length_->setObjectName("pathTrimLength");
  trim_length_->setSuffix(tr(" mm"));
  trim_length_->setDecimals(1);
  trim_length_->setRange(0.1, 10000);
  trim_length_->setValue(5);
  trim_length_->setToolTip(tr("How much a trim takes off an end of each selected path"));
  auto button = [this](const char* name, const QString& text, const QString& tip) {
    auto* b = new QPushButton(text, this);
    b->setObjectName(name);
    b->setToolTip(tip);
    return b;
  };
  trim_start_ = button("pathTrimStart", tr("Trim start"), tr("Shorten the selected paths at their start (undoable)"));
  trim_end_ = button("pathTrimEnd", tr("Trim end"), tr("Shorten the selected paths at their end (undoable)"));
  reverse_ = button("pathReverse", tr("Reverse"), tr("Travel the selected paths the other way (undoable)"));
  delete_ = button("pathDelete", tr("Delete"), tr("Delete the selected paths (undoable)"));
  grid->addWidget(trim_length_, 1, 0);
  grid->addWidget(trim_start_, 1, 1);
  grid->addWidget(trim_end_, 1, 2);
  grid->addWidget(reverse_, 2, 0);
  grid->addWidget(delete_, 2, 1);
  Session* s = workbench_->session();
  PathEdits* edits = workbench_->pathEdits();
  auto length = [this] { return trim_length_->value() / 1000.0; };
  connect(trim_start_, &QPushButton::clicked, this,
          [s, edits, length] { edits->trim(s->pathSelection(), edit::PathEnd::Start, length()); });
  connect(trim_end_, &QPushButton::clicked, this,
          [s, edits, length] { edits->trim(s->pathSelection(), edit::PathEnd::End, length()); });
  connect(reverse_, &QPushButton::clicked, this, [s, edits] { edits->reverse(s->pathSelection()); });
  connect(delete_, &QPushButton::clicked, this, [s, edits] { edits->remove(s->pathSelection()); });
  connect(s, &Session::pathSelectionChanged, this, &PathBox::refresh);
  connect(s, &Session::pathsChanged, this, &PathBox::refresh);
  refresh();
}

void PathBox::refresh() {
  Session* s = workbench_->session();
  QStringList rows;
  for (int id : s->pathSelection()) {
    const OrientedPath* p = findPath(s->paths(), id);
    if (!p || p->points.empty()) continue;
    rows << tr("%1 (%2%3): %4 mm, %5 samples, from %6 to %7 mm")
                .arg(QString::fromStdString(pathLabel(*p)), tr(pathKind(*p).c_str()),
                     p->kept ? QString() : tr(", dropped"))
                .arg(pathLength(p->points) * 1000, 0, 'f', 1)
                .arg(p->points.size())
                .arg(mmPoint(p->points.front().position), mmPoint(p->points.back().position));
  }
  setVisible(!rows.isEmpty());
  summary_->setText(rows.join("\n"));
}

}  // namespace seamline::app
