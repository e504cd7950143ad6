#pragma once
// A slider with two handles for an integer range (a colour channel's limits).
// Its groove shows the channel's colours; a hue range whose low end lies above
// its high end wraps around red and is drawn as the two pieces it selects.
#include <QWidget>

namespace seamline::app {

class RangeSlider : public QWidget {
  Q_OBJECT
 public:
  enum class Groove { Hue, Saturation, Value, Red, Green, Blue };

  explicit RangeSlider(QWidget* parent = nullptr);

  // `maximum`: 179 for OpenCV's hue, 255 otherwise. `wraps`: low may exceed high.
  void setChannel(Groove groove, int maximum, bool wraps);
  int low() const { return low_; }
  int high() const { return high_; }
  int maximum() const { return maximum_; }
  bool wraps() const { return wraps_; }
  // Without wrapping, low > high is taken as high..low. Emits rangeChanged when it changes.
  void setRange(int low, int high);
  // A hue range that wraps around red (only for a wrapping channel).
  bool isWrapped() const { return wraps_ && low_ > high_; }
  // The pixel position of a value on the groove (for the tests' drags).
  int positionOf(int value) const;
  bool dragging() const { return grabbed_ >= 0; }

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void rangeChanged(int low, int high);
  void dragStarted();
  void dragFinished();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  int valueAt(int x) const;
  QRect groove() const;
  QColor grooveColour(double t) const;

  Groove groove_ = Groove::Value;
  int maximum_ = 255;
  bool wraps_ = false;
  int low_ = 0, high_ = 255;
  int grabbed_ = -1;  // 0: low handle, 1: high handle
  int focused_ = 0;   // the handle the arrow keys move
};

}  // namespace seamline::app
