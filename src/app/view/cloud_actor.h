#pragma once
// The point cloud in the view, with a level of detail: the points are stored in
// a shuffled order, so the first N of them are an even subset of the cloud; the
// subset is drawn while the camera moves and the whole cloud once it stops.
#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <vector>

#include "core/types.h"

class vtkActor;
class vtkCellArray;
class vtkFloatArray;
class vtkPolyData;
class vtkRenderer;
class vtkUnsignedCharArray;

namespace seamline::edges {
struct EdgeResult;
}

namespace seamline::app {

// Capture: each capture of a cloud of several (PointCloud::views) its own colour.
enum class ColorMode { Rgb, Height, Plane, Capture };

class CloudActor {
 public:
  explicit CloudActor(vtkRenderer* renderer);
  ~CloudActor();

  // Rebuilds from `cloud` (points without coordinates are left out). At most
  // drawBudget() points are drawn: an even subset (the first of the shuffled
  // order) when the cloud has more, so that a 10 M-point capture neither holds
  // the view's copies of every point nor takes seconds a frame. The cloud is
  // kept (shared) for its colours, which are not copied.
  void setCloud(std::shared_ptr<const PointCloud> cloud);
  // 1.5 M: about a point a pixel of a full-screen view; each drawn point costs
  // about 45 bytes (VTK's copies, Mesa's buffers), so that this, not the
  // cloud, sets the view's memory (docs/benchmarks.md, "Ten million points").
  static constexpr std::size_t kDefaultDrawBudget = 1'500'000;
  // At rest the cloud is drawn in pieces of this many points, each waiting for
  // the one before it (cloud_actor.cpp says why).
  static constexpr std::size_t kPiecePoints = 100'000;
  // At least 100 000. With `cloud` (the one drawn now) it applies at once and
  // keeps the labels, masks and colour mode; without, from the next setCloud.
  void setDrawBudget(std::size_t points, const PointCloud* cloud = nullptr);
  std::size_t drawBudget() const { return draw_budget_; }
  // The cloud's points with coordinates (pointCount() of them are drawn).
  std::size_t finiteCount() const { return finite_count_; }
  void clear();
  // Plane labels for ColorMode::Plane and the "height" direction (the largest
  // plane's free-space normal); null clears them. The result is kept (shared)
  // for planeOf.
  void setResult(std::shared_ptr<const edges::EdgeResult> result);
  void setColorMode(ColorMode mode);
  // Points outside a pass-through being set up are greyed: 1 per cloud point
  // inside; null: none greyed.
  void setInsideMask(const std::vector<std::uint8_t>* inside);
  // The colour tool's mask: the marked points (1 per cloud point) drawn in
  // `colour`, the others dimmed; null: none marked.
  void setMarkMask(const std::vector<std::uint8_t>* marked, Rgb colour);
  ColorMode colorMode() const { return mode_; }
  void setPointSize(double pixels);
  void setVisible(bool visible);
  bool visible() const { return visible_; }

  // Draw the subset (true) or the whole cloud.
  void setLod(bool lod);
  // The pieces drawn when the whole cloud is: [begin, end) of pieceCount()
  // (ProgressiveRender draws a few a frame); setPieceRange(0, -1) draws all.
  void setPieceRange(std::size_t begin, std::size_t end);
  std::size_t pieceCount() const { return piece_actors_.size(); }
  // The drawn points' bounding box (empty when there are none).
  Eigen::AlignedBox3d bounds() const;
  bool lod() const { return lod_; }
  std::size_t pointCount() const { return order_.size(); }  // drawn
  // The cloud indices of the drawn points, in vtk order.
  const std::vector<std::uint32_t>& drawnPoints() const { return order_; }
  std::size_t lodCount() const { return lod_count_; }
  // Points of the subset; rebuilt only when it changes by more than a quarter.
  void setLodCount(std::size_t count);
  // Plane id of cloud point i, -1 when it belongs to none.
  int planeOf(std::size_t cloud_index) const;
  // Plane id of drawn point k (drawnPoints()[k]), as the plane colours show it.
  int drawnPlane(std::size_t k) const { return k < labels_.size() ? labels_[k] : -1; }
  // The direction "up" in the scene (the largest plane's normal, or -y).
  Eigen::Vector3d upDirection() const { return up_; }
  // False also when every point has the same colour (a scan whose RGB field
  // is all zero): such a cloud is drawn by height.
  bool hasColor() const { return has_color_; }
  // The spacing of the drawn points, m, as arealSpacing (point_size.h) measures
  // it; 0 when there is no cloud.
  double spacing() const { return spacing_; }

 private:
  void updateColors();
  void rebuildLodCells();

  vtkRenderer* renderer_;
  // The whole cloud in pieces of kPiecePoints (drawn at rest), and the subset.
  std::vector<vtkSmartPointer<vtkPolyData>> pieces_;
  std::vector<vtkSmartPointer<vtkActor>> piece_actors_;
  vtkSmartPointer<vtkPolyData> subset_;
  vtkSmartPointer<vtkActor> subset_actor_;
  vtkSmartPointer<vtkUnsignedCharArray> colors_;
  vtkSmartPointer<vtkFloatArray> coords_;  // the drawn points' x y z, in vtk order
  std::vector<std::uint32_t> order_;       // vtk point k = cloud point order_[k] (the drawn ones)
  std::vector<std::int16_t> labels_;       // plane id per drawn point (-1: none; empty: no result)
  std::shared_ptr<const PointCloud> cloud_;
  std::shared_ptr<const edges::EdgeResult> result_;
  std::vector<std::uint32_t> view_begins_;  // the cloud's captures' first points (Capture)
  std::vector<std::uint8_t> inside_;        // per cloud point; empty: no greying
  std::vector<std::uint8_t> marked_;        // per cloud point; empty: no colour mask
  Rgb mark_colour_{255, 0, 255};
  Eigen::Vector3d up_ = -Eigen::Vector3d::UnitY();
  ColorMode mode_ = ColorMode::Rgb;
  bool has_color_ = false;
  double spacing_ = 0;
  bool lod_ = false;
  bool visible_ = true;
  std::size_t lod_count_ = 0;
  std::size_t piece_begin_ = 0, piece_end_ = static_cast<std::size_t>(-1);
  std::size_t cloud_size_ = 0;
  std::size_t finite_count_ = 0;
  std::size_t draw_budget_ = kDefaultDrawBudget;
};

// The colour of plane `id` in the view and in the lines table.
Rgb planeColor(int id);

}  // namespace seamline::app
