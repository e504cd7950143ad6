#include "app/panels/colour_panel.h"

#include <QColor>
#include <QLabel>
#include <QMouseEvent>
#include <QSpinBox>

#include <algorithm>
#include <cmath>

#include "app/panels/range_slider.h"
#include "app/seam_paths.h"
#include "ui_colour_panel.h"

namespace seamline::app {

namespace {
IntRange& rangeOf(SeamParams& p, Channel c) {
  switch (c) {
    case Channel::Hue: return p.hue;
    case Channel::Sat: return p.sat;
    case Channel::Val: return p.val;
    case Channel::Red: return p.red;
    case Channel::Green: return p.green;
    case Channel::Blue: return p.blue;
  }
  return p.val;
}
}  // namespace

ColourPanel::ColourPanel(QWidget* parent) : QWidget(parent), ui_(std::make_unique<Ui::ColourPanel>()) {
  ui_->setupUi(this);
  addChannel(Channel::Hue, tr("H"), 0);
  addChannel(Channel::Sat, tr("S"), 1);
  addChannel(Channel::Val, tr("V"), 2);
  addChannel(Channel::Red, tr("R"), 0);
  addChannel(Channel::Green, tr("G"), 1);
  addChannel(Channel::Blue, tr("B"), 2);
  ui_->image->hide();
  ui_->image->installEventFilter(this);
  ui_->image->setCursor(Qt::CrossCursor);
  setParams(SeamParams{});
  connect(ui_->colourSpace, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this](int index) {
    ui_->channels->setCurrentIndex(index);
    updateWrapNote();
    if (!updating_) emit paramsEdited();
  });
  connect(ui_->clipDistance, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] {
    if (!updating_) emit paramsEdited();
  });
  connect(ui_->presetRed, &QPushButton::clicked, this, [this] { applyPreset(MarkerPreset::Red); });
  connect(ui_->presetGreen, &QPushButton::clicked, this, [this] { applyPreset(MarkerPreset::Green); });
  connect(ui_->presetBlue, &QPushButton::clicked, this, [this] { applyPreset(MarkerPreset::Blue); });
  connect(ui_->pickColour, &QPushButton::toggled, this, &ColourPanel::pickRequested);
  connect(ui_->extract, &QPushButton::clicked, this, &ColourPanel::extractRequested);
  connect(ui_->trimStart, &QPushButton::clicked, this,
          [this] { emit trimRequested(edit::PathEnd::Start, trimLength()); });
  connect(ui_->trimEnd, &QPushButton::clicked, this, [this] { emit trimRequested(edit::PathEnd::End, trimLength()); });
  connect(ui_->reverse, &QPushButton::clicked, this, &ColourPanel::reverseRequested);
  connect(ui_->deletePath, &QPushButton::clicked, this, &ColourPanel::deleteRequested);
  connect(ui_->exportPath, &QPushButton::clicked, this, &ColourPanel::exportRequested);
  setPaths({}, false);
}

ColourPanel::~ColourPanel() = default;

void ColourPanel::addChannel(Channel channel, const QString& name, int row) {
  const int c = static_cast<int>(channel);
  const bool hsv = channel == Channel::Hue || channel == Channel::Sat || channel == Channel::Val;
  auto* grid = hsv ? ui_->hsvGrid : ui_->rgbGrid;
  auto* page = hsv ? ui_->hsvPage : ui_->rgbPage;
  static const RangeSlider::Groove grooves[] = {RangeSlider::Groove::Hue,   RangeSlider::Groove::Saturation,
                                                RangeSlider::Groove::Value, RangeSlider::Groove::Red,
                                                RangeSlider::Groove::Green, RangeSlider::Groove::Blue};
  static const char* names[] = {"hue", "sat", "val", "red", "green", "blue"};
  // OpenCV's 8-bit hue runs 0-179; 180 is 0 again (the thesis' red row ends there).
  const int maximum = channel == Channel::Hue ? 180 : 255;
  auto* label = new QLabel(name, page);
  auto* slider = new RangeSlider(page);
  slider->setObjectName(QString("%1Slider").arg(names[c]));
  slider->setChannel(grooves[c], maximum, channel == Channel::Hue);
  auto* lo = new QSpinBox(page);
  auto* hi = new QSpinBox(page);
  lo->setObjectName(QString("%1Min").arg(names[c]));
  hi->setObjectName(QString("%1Max").arg(names[c]));
  for (auto* box : {lo, hi}) {
    box->setRange(0, maximum);
    box->setKeyboardTracking(false);
  }
  lo->setToolTip(channel == Channel::Hue ? tr("Lowest hue (above the highest: the range wraps around red)")
                                         : tr("Lowest value kept"));
  hi->setToolTip(tr("Highest value kept"));
  grid->addWidget(label, row, 0);
  grid->addWidget(slider, row, 1);
  grid->addWidget(lo, row, 2);
  grid->addWidget(hi, row, 3);
  grid->setColumnStretch(1, 1);
  sliders_[c] = slider;
  min_[c] = lo;
  max_[c] = hi;
  connect(slider, &RangeSlider::rangeChanged, this, [this] {
    syncBoxes();
    updateWrapNote();
    if (!updating_) emit paramsEdited();
  });
  connect(slider, &RangeSlider::dragStarted, this, &ColourPanel::dragStarted);
  connect(slider, &RangeSlider::dragFinished, this, &ColourPanel::dragFinished);
  auto fromBoxes = [this, slider, lo, hi] {
    if (updating_) return;
    slider->setRange(lo->value(), hi->value());
    syncBoxes();  // a non-wrapping channel may have swapped them
  };
  connect(lo, QOverload<int>::of(&QSpinBox::valueChanged), this, fromBoxes);
  connect(hi, QOverload<int>::of(&QSpinBox::valueChanged), this, fromBoxes);
}

void ColourPanel::syncBoxes() {
  const bool was = updating_;
  updating_ = true;
  for (int c = 0; c < 6; ++c) {
    min_[c]->setValue(sliders_[c]->low());
    max_[c]->setValue(sliders_[c]->high());
  }
  updating_ = was;
}

void ColourPanel::updateWrapNote() {
  ui_->wrapNote->setVisible(ui_->colourSpace->currentIndex() == 0 && slider(Channel::Hue)->isWrapped());
}

SeamParams ColourPanel::params() const {
  SeamParams p = base_;
  p.color_space = ui_->colourSpace->currentIndex() == 1 ? ColorSpace::Rgb : ColorSpace::Hsv;
  for (int c = 0; c < 6; ++c) {
    IntRange& r = rangeOf(p, static_cast<Channel>(c));
    r.min = sliders_[c]->low();
    r.max = sliders_[c]->high();
  }
  p.clip_distance = ui_->clipDistance->value() / 1000.0;
  return p;
}

void ColourPanel::setParams(const SeamParams& params) {
  const bool was = updating_;
  updating_ = true;
  base_ = params;
  ui_->colourSpace->setCurrentIndex(params.color_space == ColorSpace::Rgb ? 1 : 0);
  ui_->channels->setCurrentIndex(ui_->colourSpace->currentIndex());
  for (int c = 0; c < 6; ++c) {
    const IntRange& r = rangeOf(base_, static_cast<Channel>(c));
    sliders_[c]->setRange(static_cast<int>(r.min), static_cast<int>(r.max));
  }
  ui_->clipDistance->setValue(params.clip_distance * 1000.0);
  syncBoxes();
  updateWrapNote();
  updating_ = was;
}

void ColourPanel::applyPreset(MarkerPreset preset) {
  // The thesis' rows (OpenCV 8-bit HSV); value left open, as there.
  SeamParams p = params();
  p.color_space = ColorSpace::Hsv;
  p.val = {0, 255};
  switch (preset) {
    case MarkerPreset::Red: p.hue = {160, 180}, p.sat = {100, 255}; break;
    case MarkerPreset::Green: p.hue = {30, 50}, p.sat = {80, 255}; break;
    case MarkerPreset::Blue: p.hue = {110, 120}, p.sat = {110, 255}; break;
  }
  const SeamParams keep = base_;
  setParams(p);
  // The preset changes the ranges only; the rest stays as the session has it.
  base_ = keep;
  emit paramsEdited();
}

Rgb ColourPanel::maskColour() const {
  const SeamParams p = params();
  QColor centre;
  if (p.color_space == ColorSpace::Hsv) {
    int lo = static_cast<int>(p.hue.min), hi = static_cast<int>(p.hue.max);
    if (lo > hi) hi += 180;                                    // wrapped around red
    const double h = std::fmod((lo + hi) / 2.0, 180.0) * 2.0;  // degrees
    centre = QColor::fromHsvF(std::fmod(h + 180.0, 360.0) / 360.0, 1.0, 1.0);
  } else {
    auto mid = [](const IntRange& r) { return 255 - static_cast<int>((r.min + r.max) / 2); };
    centre = QColor(mid(p.red), mid(p.green), mid(p.blue));
    // A grey complement reads badly on grey steel: fall back to magenta.
    if (std::abs(centre.red() - centre.green()) < 40 && std::abs(centre.green() - centre.blue()) < 40)
      centre = QColor(255, 0, 255);
  }
  return Rgb{static_cast<std::uint8_t>(centre.red()), static_cast<std::uint8_t>(centre.green()),
             static_cast<std::uint8_t>(centre.blue())};
}

void ColourPanel::setMarked(std::size_t marked, std::size_t total) {
  ui_->markedCount->setText(
      total ? tr("%1 of %2 points (%3 %)").arg(marked).arg(total).arg(100.0 * double(marked) / double(total), 0, 'f', 2)
            : tr("-"));
}

void ColourPanel::setImage(const QImage& image) {
  image_ = image;
  ui_->image->setVisible(!image.isNull());
  if (image.isNull()) return;
  const int w = std::max(160, ui_->image->width());
  ui_->image->setPixmap(QPixmap::fromImage(image.scaledToWidth(w, Qt::FastTransformation)));
}

void ColourPanel::setPaths(const std::vector<OrientedPath>& paths, bool has_calibration) {
  std::vector<const OrientedPath*> colour;
  for (const auto& p : paths)
    if (!isCurve(p)) colour.push_back(&p);
  const int chosen = ui_->pathChoice->currentData().isValid() ? ui_->pathChoice->currentData().toInt() : -1;
  {
    QSignalBlocker block(ui_->pathChoice);
    ui_->pathChoice->clear();
    if (colour.size() != 1) ui_->pathChoice->addItem(tr("All %n colour path(s)", nullptr, int(colour.size())), -1);
    for (const OrientedPath* p : colour)
      ui_->pathChoice->addItem(tr("%1: %2 mm, %3 samples%4")
                                   .arg(QString::fromStdString(pathLabel(*p)))
                                   .arg(pathLength(p->points) * 1000, 0, 'f', 1)
                                   .arg(p->points.size())
                                   .arg(p->kept ? QString() : tr(" (dropped)")),
                               p->id);
    const int at = ui_->pathChoice->findData(chosen);
    ui_->pathChoice->setCurrentIndex(std::max(0, at));
  }
  colour_ids_.clear();
  for (const OrientedPath* p : colour) colour_ids_.push_back(p->id);
  const bool any = !colour.empty();
  for (auto* b : {ui_->trimStart, ui_->trimEnd, ui_->reverse, ui_->deletePath}) b->setEnabled(any);
  ui_->exportPath->setEnabled(std::any_of(paths.begin(), paths.end(), [](const OrientedPath& p) { return p.kept; }));
  ui_->trimLength->setEnabled(any);
  ui_->pathChoice->setEnabled(colour.size() > 1);
  if (!any) {
    ui_->pathInfo->setText(tr("No path yet: Extract makes one."));
    return;
  }
  double length = 0;
  std::size_t samples = 0;
  for (const OrientedPath* p : colour) {
    length += pathLength(p->points);
    samples += p->points.size();
  }
  const QString calibrated = has_calibration ? tr("; a calibration is loaded (robot frame available)") : QString();
  ui_->pathInfo->setText(
      colour.size() == 1
          ? tr("%1 mm, %2 samples%3").arg(length * 1000, 0, 'f', 1).arg(samples).arg(calibrated)
          : tr("%1 paths, %2 mm in all%3").arg(colour.size()).arg(length * 1000, 0, 'f', 1).arg(calibrated));
}

std::vector<int> ColourPanel::chosenPathIds() const {
  const int chosen = ui_->pathChoice->currentData().toInt();
  if (chosen >= 0 && std::find(colour_ids_.begin(), colour_ids_.end(), chosen) != colour_ids_.end()) return {chosen};
  return colour_ids_;
}

bool ColourPanel::everyBlob() const { return ui_->everyBlob->isChecked(); }

void ColourPanel::setPicking(bool on) {
  QSignalBlocker block(ui_->pickColour);
  ui_->pickColour->setChecked(on);
}

double ColourPanel::trimLength() const { return ui_->trimLength->value() / 1000.0; }

bool ColourPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == ui_->image && event->type() == QEvent::MouseButtonPress && !image_.isNull()) {
    const QPixmap pixmap = ui_->image->pixmap(Qt::ReturnByValue);
    if (pixmap.isNull()) return false;
    const QPixmap* shown = &pixmap;
    const QPoint pos = static_cast<QMouseEvent*>(event)->pos();
    // The pixmap is centred in the label.
    const int ox = (ui_->image->width() - shown->width()) / 2, oy = (ui_->image->height() - shown->height()) / 2;
    const double scale = double(image_.width()) / shown->width();
    const int x = static_cast<int>((pos.x() - ox) * scale), y = static_cast<int>((pos.y() - oy) * scale);
    if (x >= 0 && y >= 0 && x < image_.width() && y < image_.height()) emit imagePicked(x, y);
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

QImage maskImage(const PointCloud& cloud, const std::vector<std::uint8_t>& mask, Rgb colour) {
  if (!cloud.isOrganized() || !cloud.hasColor()) return {};
  QImage image(static_cast<int>(cloud.width), static_cast<int>(cloud.height), QImage::Format_RGB888);
  const bool masked = mask.size() == cloud.size();
  for (std::uint32_t y = 0; y < cloud.height; ++y) {
    uchar* row = image.scanLine(static_cast<int>(y));
    for (std::uint32_t x = 0; x < cloud.width; ++x) {
      const std::size_t i = std::size_t(y) * cloud.width + x;
      Rgb c = cloud.colors[i];
      if (masked) {
        if (mask[i])
          c = colour;
        else
          c = Rgb{static_cast<std::uint8_t>(c.r * 0.55), static_cast<std::uint8_t>(c.g * 0.55),
                  static_cast<std::uint8_t>(c.b * 0.55)};
      }
      row[3 * x] = c.r;
      row[3 * x + 1] = c.g;
      row[3 * x + 2] = c.b;
    }
  }
  return image;
}

}  // namespace seamline::app
