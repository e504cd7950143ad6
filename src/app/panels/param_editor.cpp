#include "app/panels/param_editor.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSpinBox>

#include <climits>
#include <cmath>

#include "app/panels/quantity_edit.h"
#include "app/qt_text.h"

namespace seamline::app {

namespace {

bool fitsInt(const ParamInfo& p) { return p.min >= INT_MIN && p.max <= INT_MAX; }

}  // namespace

ParamEditor::ParamEditor(const ParamInfo& info, QWidget* parent) : QWidget(parent), info_(info) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  const ParamValue def = info.get(Config{});
  auto emitEdited = [this] {
    if (!updating_) emit edited();
  };
  auto addQuantity = [&](double typical) {
    auto* q = new QuantityEdit(info.zero_means_off ? std::min(0.0, info.min) : info.min, info.max, typical, this);
    connect(q, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, emitEdited);
    parts_ << q;
    layout->addWidget(q, 1);
  };
  auto addInt = [&](int lo, int hi) {
    auto* s = new QSpinBox(this);
    s->setRange(lo, hi);
    s->setKeyboardTracking(false);
    connect(s, QOverload<int>::of(&QSpinBox::valueChanged), this, emitEdited);
    parts_ << s;
    layout->addWidget(s, 1);
  };
  switch (info.kind) {
    case ParamKind::Bool: {
      auto* c = new QCheckBox(this);
      connect(c, &QCheckBox::toggled, this, emitEdited);
      parts_ << c;
      layout->addWidget(c, 1);
      break;
    }
    case ParamKind::Int:
      if (fitsInt(info)) {
        addInt(static_cast<int>(info.min), static_cast<int>(info.max));
      } else {  // seeds: beyond a spin box's int
        auto* e = new QLineEdit(this);
        connect(e, &QLineEdit::editingFinished, this, emitEdited);
        parts_ << e;
        layout->addWidget(e, 1);
      }
      break;
    case ParamKind::Real: addQuantity(std::get<double>(def)); break;
    case ParamKind::Range: {
      const Range r = std::get<Range>(def);
      addQuantity(std::isfinite(r.min) ? r.min : 1.0);
      addQuantity(std::isfinite(r.max) ? r.max : 1.0);
      break;
    }
    case ParamKind::IntRange:
      addInt(static_cast<int>(info.min), static_cast<int>(info.max));
      addInt(static_cast<int>(info.min), static_cast<int>(info.max));
      break;
    case ParamKind::Vector3:
      for (int i = 0; i < 3; ++i) addQuantity(0.1);
      break;
    case ParamKind::Choice: {
      auto* c = new QComboBox(this);
      for (const auto& choice : info.choices) c->addItem(qs(choice));
      connect(c, QOverload<int>::of(&QComboBox::currentIndexChanged), this, emitEdited);
      parts_ << c;
      layout->addWidget(c, 1);
      break;
    }
  }
  // Narrow enough for the dock: a spin box would size itself for its range's widest number.
  for (QWidget* part : parts_) part->setMinimumWidth(56);
  setValue(def);
}

ParamValue ParamEditor::value() const {
  auto quantity = [this](int i) { return static_cast<QuantityEdit*>(parts_[i])->quantity(); };
  auto integer = [this](int i) { return static_cast<QSpinBox*>(parts_[i])->value(); };
  switch (info_.kind) {
    case ParamKind::Bool: return static_cast<QCheckBox*>(parts_[0])->isChecked();
    case ParamKind::Int:
      if (fitsInt(info_)) return static_cast<long long>(integer(0));
      return static_cast<QLineEdit*>(parts_[0])->text().trimmed().toLongLong();
    case ParamKind::Real: return quantity(0);
    case ParamKind::Range: return Range{quantity(0), quantity(1)};
    case ParamKind::IntRange: return IntRange{integer(0), integer(1)};
    case ParamKind::Vector3: return Eigen::Vector3d(quantity(0), quantity(1), quantity(2));
    case ParamKind::Choice: return static_cast<QComboBox*>(parts_[0])->currentText().toStdString();
  }
  return {};
}

void ParamEditor::setValue(const ParamValue& v) {
  updating_ = true;
  auto quantity = [this](int i, double x) { static_cast<QuantityEdit*>(parts_[i])->setQuantity(x); };
  auto integer = [this](int i, int x) { static_cast<QSpinBox*>(parts_[i])->setValue(x); };
  switch (info_.kind) {
    case ParamKind::Bool: static_cast<QCheckBox*>(parts_[0])->setChecked(std::get<bool>(v)); break;
    case ParamKind::Int:
      if (fitsInt(info_))
        integer(0, static_cast<int>(std::get<long long>(v)));
      else
        static_cast<QLineEdit*>(parts_[0])->setText(QString::number(std::get<long long>(v)));
      break;
    case ParamKind::Real: quantity(0, std::get<double>(v)); break;
    case ParamKind::Range:
      quantity(0, std::get<Range>(v).min);
      quantity(1, std::get<Range>(v).max);
      break;
    case ParamKind::IntRange:
      integer(0, std::get<IntRange>(v).min);
      integer(1, std::get<IntRange>(v).max);
      break;
    case ParamKind::Vector3:
      for (int i = 0; i < 3; ++i) quantity(i, std::get<Eigen::Vector3d>(v)[i]);
      break;
    case ParamKind::Choice: static_cast<QComboBox*>(parts_[0])->setCurrentText(qs(std::get<std::string>(v))); break;
  }
  updating_ = false;
}

void ParamEditor::setError(const QString& message) {
  for (QWidget* w : parts_) {
    w->setStyleSheet(message.isEmpty() ? QString() : QString("background: #f3c1c1;"));
    w->setToolTip(message);  // empty: the editor's own tooltip (the key's help) shows again
  }
}

}  // namespace seamline::app
