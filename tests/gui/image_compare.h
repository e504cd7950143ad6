#pragma once
// Screenshot tests against committed baselines (F3D's approach): a pixel
// differs when a channel is off by more than `channel_tolerance`; the test
// fails when more than `max_fraction` of the pixels differ, and then writes the
// actual image and a diff image (differing pixels red) beside the build.
#include <QImage>
#include <QString>

namespace seamline::testing {

struct ImageComparison {
  bool ok = false;
  double different_fraction = 1;
  QString message;
};

// Baselines live in tests/gui/baselines/NAME.png; with SEAMLINE_UPDATE_BASELINES=1
// in the environment the image is written there instead (and the check passes).
ImageComparison compareWithBaseline(const QImage& image, const QString& name, int channel_tolerance = 24,
                                    double max_fraction = 0.01);

// The seams, ends and corners on their own: they cover well under 1 % of a
// view, so the whole-image comparison cannot see them go. A pixel is a seam
// pixel when its hue is within 15 deg of one of the seams' colours (concave,
// convex, selected, corner) and it is saturated and bright enough to be one
// (lit tubes keep their hue, grey and brown cloud points do not have it).
QImage seamMask(const QImage& image);

// The seam pixels of `image` against those of the baseline NAME: at least
// `min_pixels` in the baseline, and at most `max_missing` of them without a seam
// pixel of the image within 2 px (and the other way round). Fails without a
// baseline; the images are written beside the build when it fails.
ImageComparison compareSeamsWithBaseline(const QImage& image, const QString& name, int min_pixels = 300,
                                         double max_missing = 0.15);

}  // namespace seamline::testing
