#include "gui/image_compare.h"

#include <QColor>
#include <QDir>

#include <algorithm>
#include <cstdlib>

namespace seamline::testing {

ImageComparison compareWithBaseline(const QImage& image_in, const QString& name, int channel_tolerance,
                                    double max_fraction) {
  ImageComparison r;
  const QImage image = image_in.convertToFormat(QImage::Format_RGB32);
  const QString baseline = QDir(SEAMLINE_SOURCE_DIR).filePath("tests/gui/baselines/" + name + ".png");
  if (qEnvironmentVariableIsSet("SEAMLINE_UPDATE_BASELINES")) {
    r.ok = image.save(baseline);
    r.different_fraction = 0;
    r.message = r.ok ? "baseline written: " + baseline : "cannot write " + baseline;
    return r;
  }
  const QImage expected = QImage(baseline).convertToFormat(QImage::Format_RGB32);
  const QString outDir = QDir(SEAMLINE_BINARY_DIR).filePath("rendering-diff");
  QDir().mkpath(outDir);
  const QString actualPath = QDir(outDir).filePath(name + "-actual.png");
  if (expected.isNull()) {
    image.save(actualPath);
    r.message = "no baseline " + baseline + " (the actual image is in " + actualPath +
                "; run with SEAMLINE_UPDATE_BASELINES=1 to make it the baseline)";
    return r;
  }
  if (expected.size() != image.size()) {
    image.save(actualPath);
    r.message = QString("size %1x%2, baseline %3x%4 (actual in %5)")
                    .arg(image.width())
                    .arg(image.height())
                    .arg(expected.width())
                    .arg(expected.height())
                    .arg(actualPath);
    return r;
  }
  QImage diff(image.size(), QImage::Format_RGB32);
  long long differing = 0;
  for (int y = 0; y < image.height(); ++y) {
    const QRgb* a = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    const QRgb* b = reinterpret_cast<const QRgb*>(expected.constScanLine(y));
    QRgb* d = reinterpret_cast<QRgb*>(diff.scanLine(y));
    for (int x = 0; x < image.width(); ++x) {
      const int delta = std::max({std::abs(qRed(a[x]) - qRed(b[x])), std::abs(qGreen(a[x]) - qGreen(b[x])),
                                  std::abs(qBlue(a[x]) - qBlue(b[x]))});
      const int grey = qGray(b[x]) / 3;
      if (delta > channel_tolerance) {
        ++differing;
        d[x] = qRgb(255, 0, 0);
      } else {
        d[x] = qRgb(grey, grey, grey);
      }
    }
  }
  r.different_fraction = double(differing) / double(image.width() * image.height());
  r.ok = r.different_fraction <= max_fraction;
  if (!r.ok) {
    const QString diffPath = QDir(outDir).filePath(name + "-diff.png");
    image.save(actualPath);
    diff.save(diffPath);
    r.message = QString("%1 % of the pixels differ from %2 (allowed %3 %); actual: %4, diff: %5")
                    .arg(100 * r.different_fraction, 0, 'f', 2)
                    .arg(baseline)
                    .arg(100 * max_fraction, 0, 'f', 2)
                    .arg(actualPath, diffPath);
  }
  return r;
}

namespace {

// Hues of the seam colours of app/view/lines_actor.h (SeamColors), in degrees.
constexpr int kSeamHues[] = {23, 204, 60, 302};

// Seam pixels of `mask` (white) that have none of `other`'s within `reach` pixels.
long long unmatched(const QImage& mask, const QImage& other, int reach, long long* total) {
  long long missing = 0;
  *total = 0;
  for (int y = 0; y < mask.height(); ++y)
    for (int x = 0; x < mask.width(); ++x) {
      if (qRed(mask.pixel(x, y)) == 0) continue;
      ++*total;
      bool found = false;
      for (int dy = -reach; dy <= reach && !found; ++dy)
        for (int dx = -reach; dx <= reach && !found; ++dx) {
          const int u = x + dx, v = y + dy;
          found = u >= 0 && v >= 0 && u < other.width() && v < other.height() && qRed(other.pixel(u, v)) != 0;
        }
      missing += !found;
    }
  return missing;
}

}  // namespace

QImage seamMask(const QImage& image) {
  QImage mask(image.size(), QImage::Format_RGB32);
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = QColor(image.pixel(x, y)).toHsv();
      bool seam = false;
      if (c.hsvSaturationF() >= 0.55 && c.valueF() >= 0.3 && c.hsvHue() >= 0)
        for (int hue : kSeamHues) {
          const int d = std::abs(c.hsvHue() - hue) % 360;
          seam = seam || std::min(d, 360 - d) <= 15;
        }
      mask.setPixel(x, y, seam ? qRgb(255, 255, 255) : qRgb(0, 0, 0));
    }
  return mask;
}

ImageComparison compareSeamsWithBaseline(const QImage& image, const QString& name, int min_pixels, double max_missing) {
  ImageComparison r;
  const QString baseline = QDir(SEAMLINE_SOURCE_DIR).filePath("tests/gui/baselines/" + name + ".png");
  const QImage expected = QImage(baseline).convertToFormat(QImage::Format_RGB32);
  if (expected.isNull() || expected.size() != image.size()) {
    r.message = "no baseline " + baseline + " of the image's size";
    return r;
  }
  const QImage want = seamMask(expected), got = seamMask(image.convertToFormat(QImage::Format_RGB32));
  long long wanted = 0, drawn = 0;
  const long long lost = unmatched(want, got, 2, &wanted);
  const long long extra = unmatched(got, want, 2, &drawn);
  r.different_fraction = wanted > 0 ? double(lost) / double(wanted) : 1.0;
  const double extra_fraction = drawn > 0 ? double(extra) / double(drawn) : 0.0;
  r.ok = wanted >= min_pixels && r.different_fraction <= max_missing && extra_fraction <= max_missing;
  r.message = QString(
                  "seam pixels: %1 in the baseline %2, %3 of them missing (%4 %), %5 drawn, %6 of them "
                  "not in the baseline (allowed %7 % each way, at least %8 in the baseline)")
                  .arg(wanted)
                  .arg(baseline)
                  .arg(lost)
                  .arg(100 * r.different_fraction, 0, 'f', 1)
                  .arg(drawn)
                  .arg(extra)
                  .arg(100 * max_missing, 0, 'f', 0)
                  .arg(min_pixels);
  if (!r.ok) {
    const QString outDir = QDir(SEAMLINE_BINARY_DIR).filePath("rendering-diff");
    QDir().mkpath(outDir);
    image.save(QDir(outDir).filePath(name + "-seams-actual.png"));
    got.save(QDir(outDir).filePath(name + "-seams-mask.png"));
    want.save(QDir(outDir).filePath(name + "-seams-baseline-mask.png"));
  }
  return r;
}

}  // namespace seamline::testing
