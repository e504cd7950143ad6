#include "app/panels/range_slider.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace seamline::app {

namespace {
constexpr int kHandle = 7;  // half width of a handle, px
}

RangeSlider::RangeSlider(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void RangeSlider::setChannel(Groove groove, int maximum, bool wraps) {
  groove_ = groove;
  maximum_ = std::max(1, maximum);
  wraps_ = wraps;
  low_ = std::clamp(low_, 0, maximum_);
  high_ = std::clamp(high_, 0, maximum_);
  update();
}

void RangeSlider::setRange(int low, int high) {
  low = std::clamp(low, 0, maximum_);
  high = std::clamp(high, 0, maximum_);
  if (!wraps_ && low > high) std::swap(low, high);
  if (low == low_ && high == high_) return;
  low_ = low;
  high_ = high;
  update();
  emit rangeChanged(low_, high_);
}

QSize RangeSlider::sizeHint() const { return QSize(220, 26); }
QSize RangeSlider::minimumSizeHint() const { return QSize(120, 26); }

QRect RangeSlider::groove() const { return QRect(kHandle, 7, std::max(1, width() - 2 * kHandle), 12); }

int RangeSlider::positionOf(int value) const {
  const QRect g = groove();
  return g.left() + static_cast<int>(std::lround(double(value) / maximum_ * (g.width() - 1)));
}

int RangeSlider::valueAt(int x) const {
  const QRect g = groove();
  return std::clamp(static_cast<int>(std::lround(double(x - g.left()) / (g.width() - 1) * maximum_)), 0, maximum_);
}

QColor RangeSlider::grooveColour(double t) const {
  switch (groove_) {
    case Groove::Hue: return QColor::fromHsvF(std::min(t, 0.9999), 1.0, 1.0);
    case Groove::Saturation: return QColor::fromHsvF(0.0, t, 1.0);
    case Groove::Value: return QColor::fromHsvF(0.0, 0.0, t);
    case Groove::Red: return QColor::fromRgbF(t, 0, 0);
    case Groove::Green: return QColor::fromRgbF(0, t, 0);
    case Groove::Blue: return QColor::fromRgbF(0, 0, t);
  }
  return Qt::gray;
}

void RangeSlider::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const QRect g = groove();
  QLinearGradient gradient(g.topLeft(), g.topRight());
  for (int i = 0; i <= 12; ++i) gradient.setColorAt(i / 12.0, grooveColour(i / 12.0));
  painter.setPen(Qt::NoPen);
  painter.setBrush(gradient);
  painter.drawRoundedRect(g, 3, 3);
  // What lies outside the range is veiled; a wrapped range keeps both ends.
  painter.setBrush(QColor(40, 40, 40, 185));
  const int a = positionOf(low_), b = positionOf(high_);
  if (isWrapped()) {
    painter.drawRect(QRect(QPoint(b, g.top()), QPoint(a, g.bottom())));
  } else {
    painter.drawRect(QRect(QPoint(g.left(), g.top()), QPoint(a, g.bottom())));
    painter.drawRect(QRect(QPoint(b, g.top()), QPoint(g.right(), g.bottom())));
  }
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(palette().color(QPalette::Mid), 1));
  painter.drawRoundedRect(g, 3, 3);
  // The selected span(s) outlined.
  painter.setPen(QPen(palette().color(QPalette::Highlight), 2));
  if (isWrapped()) {
    painter.drawLine(QPoint(a, g.bottom() + 3), QPoint(g.right(), g.bottom() + 3));
    painter.drawLine(QPoint(g.left(), g.bottom() + 3), QPoint(b, g.bottom() + 3));
  } else {
    painter.drawLine(QPoint(a, g.bottom() + 3), QPoint(b, g.bottom() + 3));
  }
  for (int h = 0; h < 2; ++h) {
    const int x = h == 0 ? a : b;
    QPainterPath handle;
    // Low handle points right, high handle left: readable when they cross in a wrap.
    handle.moveTo(x, g.top() - 4);
    handle.lineTo(x, g.bottom() + 6);
    handle.lineTo(h == 0 ? x + kHandle : x - kHandle, g.bottom() + 6);
    handle.closeSubpath();
    painter.setPen(QPen(hasFocus() && focused_ == h ? palette().color(QPalette::Highlight) : QColor(30, 30, 30), 1.2));
    painter.setBrush(QColor(245, 245, 245));
    painter.drawPath(handle);
  }
}

void RangeSlider::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const int x = event->pos().x();
  const int da = std::abs(x - positionOf(low_)), db = std::abs(x - positionOf(high_));
  // Coinciding handles: the one on the side the press is.
  grabbed_ = da < db ? 0 : (db < da ? 1 : (x < positionOf(low_) ? 0 : 1));
  focused_ = grabbed_;
  emit dragStarted();
  mouseMoveEvent(event);
}

void RangeSlider::mouseMoveEvent(QMouseEvent* event) {
  if (grabbed_ < 0) return;
  const int v = valueAt(event->pos().x());
  if (grabbed_ == 0)
    setRange(wraps_ ? v : std::min(v, high_), high_);
  else
    setRange(low_, wraps_ ? v : std::max(v, low_));
}

void RangeSlider::mouseReleaseEvent(QMouseEvent* event) {
  if (grabbed_ < 0 || event->button() != Qt::LeftButton) return;
  grabbed_ = -1;
  emit dragFinished();
}

void RangeSlider::keyPressEvent(QKeyEvent* event) {
  int step = 0;
  if (event->key() == Qt::Key_Left || event->key() == Qt::Key_Down) step = -1;
  if (event->key() == Qt::Key_Right || event->key() == Qt::Key_Up) step = 1;
  if (event->key() == Qt::Key_Tab && event->modifiers() == Qt::NoModifier && focused_ == 0) {
    focused_ = 1;
    update();
    return;
  }
  if (step == 0) return QWidget::keyPressEvent(event);
  if (event->modifiers() & Qt::ShiftModifier) step *= 10;
  if (focused_ == 0)
    setRange(wraps_ ? (low_ + step + maximum_ + 1) % (maximum_ + 1) : std::min(low_ + step, high_), high_);
  else
    setRange(low_, wraps_ ? (high_ + step + maximum_ + 1) % (maximum_ + 1) : std::max(high_ + step, low_));
}

}  // namespace seamline::app
