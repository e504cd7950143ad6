#include "app/panels/quantity_edit.h"

#include <cmath>
#include <limits>

#include "core/config_params.h"

namespace seamline::app {

namespace {
// Stand-ins for infinity inside the spin box's finite range.
constexpr double kHuge = 1e12;
}  // namespace

QuantityEdit::QuantityEdit(double lo, double hi, double typical, QWidget* parent)
    : QDoubleSpinBox(parent), lo_(lo), hi_(hi) {
  setDecimals(9);
  setRange(std::isinf(lo) ? -kHuge : lo, std::isinf(hi) ? kHuge : hi);
  setKeyboardTracking(false);  // one change when the operator is done typing, not per key
  const double magnitude = typical != 0 && std::isfinite(typical) ? std::abs(typical) : 1.0;
  // Half the leading decade: 0.005 steps by 0.0005, 30 by 5.
  setSingleStep(std::pow(10.0, std::floor(std::log10(magnitude))) / 2.0);
  setAccelerated(true);
  setCorrectionMode(QAbstractSpinBox::CorrectToNearestValue);
}

QString QuantityEdit::textFromValue(double value) const {
  if (value >= kHuge) return "inf";
  if (value <= -kHuge) return "-inf";
  // The config's own spelling (shortest round trip), without its ".inf".
  QString s = QString::fromStdString(formatParamValue(value));
  if (s.endsWith(".0")) s.chop(2);
  return s;
}

double QuantityEdit::valueFromText(const QString& text) const {
  const QString t = text.trimmed().toLower();
  if (t == "inf" || t == ".inf" || t == "+inf") return maximum();
  if (t == "-inf" || t == "-.inf") return minimum();
  return t.toDouble();
}

QValidator::State QuantityEdit::validate(QString& text, int&) const {
  const QString t = text.trimmed().toLower();
  if (t.isEmpty() || t == "-" || t == "+" || t == "." || t == "-." || t.endsWith('e') || t.endsWith("e-") ||
      QString("-inf").startsWith(t) || QString("inf").startsWith(t) || QString(".inf").startsWith(t) ||
      QString("-.inf").startsWith(t))
    return (t == "inf" || t == "-inf" || t == ".inf" || t == "-.inf") ? QValidator::Acceptable
                                                                      : QValidator::Intermediate;
  bool ok = false;
  const double v = t.toDouble(&ok);
  if (!ok) return QValidator::Invalid;
  return v >= minimum() && v <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
}

QSize QuantityEdit::sizeHint() const {
  const QSize s = QDoubleSpinBox::sizeHint();
  return {std::min(s.width(), fontMetrics().horizontalAdvance("-0.0000000") + 28), s.height()};
}

QSize QuantityEdit::minimumSizeHint() const {
  const QSize s = QDoubleSpinBox::minimumSizeHint();
  return {std::min(s.width(), fontMetrics().horizontalAdvance("0.000") + 28), s.height()};
}

double QuantityEdit::quantity() const {
  const double v = value();
  if (v >= kHuge && std::isinf(hi_)) return std::numeric_limits<double>::infinity();
  if (v <= -kHuge && std::isinf(lo_)) return -std::numeric_limits<double>::infinity();
  return v;
}

void QuantityEdit::setQuantity(double v) { setValue(std::isinf(v) ? (v > 0 ? kHuge : -kHuge) : v); }

}  // namespace seamline::app
