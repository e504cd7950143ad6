#pragma once
// The colour seam tool: the marker's colour range (H, S, V or R, G, B limits,
// each a two-handle slider with spin boxes), the thesis' presets, "pick
// colour", the clip distance, the mask's count and a 2D image of an organized
// capture with the mask; Extract; and the path's tools (trim, reverse, delete,
// export). It only edits values and asks: the window previews the mask and the
// workbench runs the engine.
#include <QImage>
#include <QWidget>

#include <memory>
#include <vector>

#include "core/config.h"
#include "core/types.h"
#include "edit/path_ops.h"

namespace Ui {
class ColourPanel;
}
class QSpinBox;

namespace seamline::app {

class RangeSlider;

enum class Channel { Hue, Sat, Val, Red, Green, Blue };
enum class MarkerPreset { Red, Green, Blue };

class ColourPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ColourPanel(QWidget* parent = nullptr);
  ~ColourPanel() override;
  Ui::ColourPanel* ui() { return ui_.get(); }

  // The seam parameters with the panel's colour space, ranges and clip over the
  // last ones set.
  SeamParams params() const;
  // Shows `params` without emitting.
  void setParams(const SeamParams& params);
  void applyPreset(MarkerPreset preset);
  RangeSlider* slider(Channel channel) const { return sliders_[static_cast<int>(channel)]; }
  QSpinBox* minBox(Channel channel) const { return min_[static_cast<int>(channel)]; }
  QSpinBox* maxBox(Channel channel) const { return max_[static_cast<int>(channel)]; }

  // The colour the marked points are drawn in: the complement of the range's centre.
  Rgb maskColour() const;
  void setMarked(std::size_t marked, std::size_t total);
  // The 2D view of an organized cloud (a null image hides it).
  void setImage(const QImage& image);
  // The document's paths: the colour ones are listed in the chooser.
  void setPaths(const std::vector<OrientedPath>& paths, bool has_calibration);
  // The colour paths the path buttons change: the chooser's, or all of them.
  std::vector<int> chosenPathIds() const;
  // Extract makes a path of every marker blob.
  bool everyBlob() const;
  void setPicking(bool on);
  double trimLength() const;  // m

 signals:
  // A range, the colour space or the clip changed (live: every handle move).
  void paramsEdited();
  void dragStarted();
  void dragFinished();
  void pickRequested(bool on);
  // A click on the 2D image at pixel (x, y) of the capture.
  void imagePicked(int x, int y);
  void extractRequested();
  void trimRequested(edit::PathEnd end, double metres);
  void reverseRequested();
  void deleteRequested();
  void exportRequested();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void addChannel(Channel channel, const QString& name, int row);
  void syncBoxes();
  void updateWrapNote();

  std::unique_ptr<Ui::ColourPanel> ui_;
  SeamParams base_;
  RangeSlider* sliders_[6] = {};
  QSpinBox* min_[6] = {};
  QSpinBox* max_[6] = {};
  QImage image_;
  std::vector<int> colour_ids_;
  bool updating_ = false;
};

// The colours of an organized cloud as an image, the points of `mask` (if not
// empty) in `colour` and the others dimmed. Null for an unorganized cloud.
QImage maskImage(const PointCloud& cloud, const std::vector<std::uint8_t>& mask, Rgb colour);

}  // namespace seamline::app
