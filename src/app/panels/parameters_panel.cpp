#include "app/panels/parameters_panel.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include "app/panels/param_editor.h"
#include "app/qt_text.h"
#include "core/config_params.h"
#include "core/errors.h"

namespace seamline::app {

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent) {
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(2, 2, 2, 2);
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* content = new QWidget(scroll);
  auto* column = new QVBoxLayout(content);
  column->setContentsMargins(4, 4, 4, 4);
  for (const auto& section : configSections()) {
    QGroupBox* group = nullptr;
    QFormLayout* form = nullptr;
    for (const auto& p : configParams()) {
      if (p.section() != section.name || p.pipeline != Pipeline::Edges) continue;
      if (!group) {
        group = new QGroupBox(qs(section.name), content);
        group->setToolTip(qs(section.help));
        form = new QFormLayout(group);
        form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
        form->setLabelAlignment(Qt::AlignRight);
        column->addWidget(group);
      }
      auto* editor = new ParamEditor(p, group);
      editor->setObjectName(qs(p.key));
      const QString tip =
          QString("<b>%1</b>%2<br>%3<br>Allowed: %4%5<br>Default: %6")
              .arg(qs(p.key), p.unit.empty() ? QString() : " [" + qs(p.unit) + "]", qs(p.help), qs(p.describeLimits()),
                   p.unit.empty() ? QString() : " " + qs(p.unit), qs(describeParamValue(p.get(Config{}))));
      editor->setToolTip(tip);
      auto* row = new QWidget(group);
      auto* rowLayout = new QHBoxLayout(row);
      rowLayout->setContentsMargins(0, 0, 0, 0);
      rowLayout->addWidget(editor, 1);
      auto* unit = new QLabel(qs(p.unit), row);
      unit->setMinimumWidth(28);
      rowLayout->addWidget(unit);
      auto* label = new QLabel(qs(p.name()), group);
      label->setToolTip(tip);
      form->addRow(label, row);
      editors_[p.key] = editor;
      connect(editor, &ParamEditor::edited, this, [this, editor] { onEdited(editor); });
    }
  }
  column->addStretch(1);
  scroll->setWidget(content);
  outer->addWidget(scroll, 1);

  auto* buttons = new QHBoxLayout;
  auto* reset = new QPushButton(tr("Defaults"), this);
  reset->setToolTip(tr("Every parameter back to config/default.yaml (undoable)"));
  auto* load = new QPushButton(tr("Load..."), this);
  load->setToolTip(tr("Read a configuration YAML (the format of seamline-cli --config)"));
  auto* save = new QPushButton(tr("Save..."), this);
  save->setToolTip(tr("Write these parameters as a configuration YAML"));
  buttons->addWidget(reset);
  buttons->addWidget(load);
  buttons->addWidget(save);
  outer->addLayout(buttons);
  connect(reset, &QPushButton::clicked, this, &ParametersPanel::resetRequested);
  connect(load, &QPushButton::clicked, this, &ParametersPanel::loadRequested);
  connect(save, &QPushButton::clicked, this, &ParametersPanel::saveRequested);
  setConfig(Config{});
}

void ParametersPanel::setConfig(const Config& config) {
  config_ = config;
  for (auto& [key, editor] : editors_) {
    editor->setValue(editor->info().get(config));
    editor->setError(QString());
  }
}

ParamEditor* ParametersPanel::editor(const std::string& key) const {
  const auto it = editors_.find(key);
  return it == editors_.end() ? nullptr : it->second;
}

void ParametersPanel::onEdited(ParamEditor* editor) {
  const ParamInfo& p = editor->info();
  const ParamValue v = editor->value();
  Config next = config_;
  try {
    p.check(v);
    p.set(next, v);
    validateConfig(next);
  } catch (const Error& e) {
    editor->setError(qs(e.what()));
    return;
  }
  editor->setError(QString());
  if (p.get(config_) == v) return;
  config_ = next;
  emit configEdited(config_);
}

}  // namespace seamline::app
