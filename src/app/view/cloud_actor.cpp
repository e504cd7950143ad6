#include "app/view/cloud_actor.h"
#include "app/view/point_size.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <vtk_glew.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>

#include "edges/edge_types.h"

namespace seamline::app {

Rgb planeColor(int id) {
  // Distinct, saturated enough to read on grey, none of them the seams' orange or blue.
  static const Rgb palette[] = {{102, 194, 165}, {231, 138, 195}, {166, 216, 84},  {229, 196, 148},
                                {141, 160, 203}, {255, 217, 47},  {179, 179, 179}, {190, 130, 90},
                                {120, 200, 230}, {200, 120, 240}, {150, 230, 170}, {240, 160, 120}};
  if (id < 0) return Rgb{95, 95, 100};
  return palette[id % (sizeof palette / sizeof palette[0])];
}

namespace {

// Mesa's software renderer (llvmpipe) bins every point of a draw into scenes
// that its rasterizer threads consume; the binning on the UI thread outruns
// them, and the scenes queue up: a 3 M-point draw held 274 MB of them (about
// 91 bytes a point) on top of everything else. So the whole cloud is drawn in
// pieces, and after each piece the renderer waits until the piece before it is
// rasterized: at most two pieces are in flight, and the binning of one still
// overlaps the rasterizing of the other. On a GPU the waits cost next to
// nothing (a piece is drawn long before the next one is submitted).
class PieceFences {
 public:
  // After a piece's draw call; `last`: the cloud's last piece of this frame.
  void pieceDrawn(bool last) {
    if (glFenceSync == nullptr) return;  // no sync objects (before OpenGL 3.2): draw unthrottled
    GLsync fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    wait(pending_);
    pending_ = fence;
    // Nothing is left pending at the end of a frame, so no sync object outlives it.
    if (last) wait(pending_);
  }

 private:
  static void wait(GLsync& fence) {
    if (!fence) return;
    glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, GLuint64(5'000'000'000));
    glDeleteSync(fence);
    fence = nullptr;
  }
  GLsync pending_ = nullptr;
};

class PieceMapper : public vtkOpenGLPolyDataMapper {
 public:
  static PieceMapper* New();
  vtkTypeMacro(PieceMapper, vtkOpenGLPolyDataMapper);
  void setPiece(std::shared_ptr<PieceFences> fences, bool last) {
    fences_ = std::move(fences);
    last_ = last;
  }
  // The last piece drawn in a frame waits for the rest (a frame may draw a few).
  void setLast(bool last) { last_ = last; }
  // The points [begin, end) of `xyz` are the piece's. VTK 9.1 would find a
  // piece's bounds from its cells (the points are shared), through a list of
  // their ids that it keeps: 8 bytes a drawn point (16 MB at 2 M points).
  void setBounds(const float* xyz, std::size_t begin, std::size_t end) {
    vtkMath::UninitializeBounds(bounds_);
    if (begin >= end) return;
    for (int a = 0; a < 3; ++a) bounds_[2 * a] = bounds_[2 * a + 1] = xyz[3 * begin + a];
    for (std::size_t k = begin; k < end; ++k)
      for (int a = 0; a < 3; ++a) {
        bounds_[2 * a] = std::min<double>(bounds_[2 * a], xyz[3 * k + a]);
        bounds_[2 * a + 1] = std::max<double>(bounds_[2 * a + 1], xyz[3 * k + a]);
      }
  }
  double* GetBounds() override { return bounds_; }
  void GetBounds(double bounds[6]) override { std::copy(bounds_, bounds_ + 6, bounds); }

 protected:
  PieceMapper() = default;
  ~PieceMapper() override = default;
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* act) override {
    Superclass::RenderPieceFinish(ren, act);
    if (fences_) fences_->pieceDrawn(last_);
  }

 private:
  std::shared_ptr<PieceFences> fences_;
  bool last_ = false;
  double bounds_[6] = {1, -1, 1, -1, 1, -1};
};
vtkStandardNewMacro(PieceMapper);

// The points [begin, end) as poly-vertex cells of up to kCellPoints points:
// about 4 bytes a point, where a vertex cell a point would take 8 (its offset
// too). Not one cell for the whole range: a vtkCellArray keeps a list of ids
// as long as its longest cell once VTK has walked it (8 bytes a point).
vtkSmartPointer<vtkCellArray> vertexCells(std::size_t begin, std::size_t end) {
  constexpr std::size_t kCellPoints = 1024;
  const std::size_t count = end - begin;
  const std::size_t cells = (count + kCellPoints - 1) / kCellPoints;
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(cells + 1));  // no points: no cell
  for (std::size_t c = 0; c <= cells; ++c)
    offsets->SetValue(static_cast<vtkIdType>(c), static_cast<std::int32_t>(std::min(count, c * kCellPoints)));
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(count));
  for (std::size_t i = 0; i < count; ++i)
    connectivity->SetValue(static_cast<vtkIdType>(i), static_cast<std::int32_t>(begin + i));
  auto cellArray = vtkSmartPointer<vtkCellArray>::New();
  cellArray->SetData(offsets, connectivity);
  return cellArray;
}

vtkSmartPointer<vtkActor> pointActor(vtkPolyData* data, vtkSmartPointer<vtkPolyDataMapper> mapper) {
  mapper->SetInputData(data);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(2);
  actor->GetProperty()->SetLighting(false);  // a point has no surface to light
  actor->PickableOff();
  return actor;
}

// Whether the colours of the drawn points say anything: a scan with its RGB
// field all zero (or all one colour) is drawn by height instead.
bool variedColours(const PointCloud& cloud, const std::vector<std::uint32_t>& drawn) {
  if (!cloud.hasColor() || drawn.empty()) return false;
  const Rgb first = cloud.colors[drawn.front()];
  for (std::uint32_t i : drawn) {
    const Rgb& c = cloud.colors[i];
    if (c.r != first.r || c.g != first.g || c.b != first.b) return true;
  }
  return false;
}

// A perceptually even ramp (viridis-like), t in [0, 1].
Rgb ramp(double t) {
  static const double stops[][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  auto mix = [&](int c) { return static_cast<std::uint8_t>(stops[i][c] + f * (stops[i + 1][c] - stops[i][c])); };
  return Rgb{mix(0), mix(1), mix(2)};
}

// The cloud indices drawn, in a shuffled order whose first N are an even
// subset: every finite point, or an even `budget` of them. A fixed seed: the
// same cloud gives the same subset (screenshots stay comparable). Over the
// budget the subset is drawn by reservoir sampling, so no list of every finite
// point (4 bytes each: 40 MB at 10 M points) is made to be cut.
std::vector<std::uint32_t> drawnOrder(const PointCloud& cloud, std::size_t budget, std::size_t& finite) {
  std::mt19937 rng(12345);
  std::vector<std::uint32_t> order;
  order.reserve(std::min(cloud.size(), budget));
  finite = 0;
  for (std::uint32_t i = 0; i < cloud.size(); ++i) {
    if (!isFinite(cloud.points[i])) continue;
    if (finite < budget) {
      order.push_back(i);
    } else {
      const std::size_t j = std::uniform_int_distribution<std::size_t>(0, finite)(rng);
      if (j < budget) order[j] = i;
    }
    ++finite;
  }
  std::shuffle(order.begin(), order.end(), rng);
  return order;
}

// The plane of each drawn point (-1: none), 2 bytes a drawn point
// (planes.max_planes is at most 1000). The cloud is labelled a range of a
// million points at a time, each plane's sorted inliers walked once: no label
// per cloud point is held (20 MB at 10 M points, at the end of a detection).
std::vector<std::int16_t> drawnLabels(const std::vector<edges::Plane>& planes, const std::vector<std::uint32_t>& drawn,
                                      std::size_t cloud_size) {
  constexpr std::size_t kRange = std::size_t(1) << 20;
  std::vector<std::int16_t> labels(drawn.size(), -1), range(std::min(cloud_size, kRange));
  std::vector<std::size_t> next(planes.size(), 0);
  for (std::size_t r0 = 0; r0 < cloud_size; r0 += kRange) {
    const std::size_t r1 = std::min(cloud_size, r0 + kRange);
    std::fill(range.begin(), range.end(), std::int16_t(-1));
    for (std::size_t p = 0; p < planes.size(); ++p) {
      const auto& in = planes[p].inliers;
      // Inliers ascend (EdgePipeline.EveryPlanesInliersAscend); were one out
      // of order, its label would be lost, never written out of the range.
      for (std::size_t& i = next[p]; i < in.size() && in[i] < r1; ++i)
        if (in[i] >= r0) range[in[i] - r0] = std::int16_t(planes[p].id);
    }
    for (std::size_t k = 0; k < drawn.size(); ++k)
      if (drawn[k] >= r0 && drawn[k] < r1) labels[k] = range[drawn[k] - r0];
  }
  return labels;
}

}  // namespace

CloudActor::CloudActor(vtkRenderer* renderer) : renderer_(renderer) {}

CloudActor::~CloudActor() { clear(); }

void CloudActor::clear() {
  for (const auto& a : piece_actors_) renderer_->RemoveActor(a);
  if (subset_actor_) renderer_->RemoveActor(subset_actor_);
  piece_actors_.clear();
  pieces_.clear();
  subset_actor_ = nullptr;
  subset_ = nullptr;
  coords_ = nullptr;
  // Swapped out, not cleared: the memory goes with them.
  std::vector<std::uint32_t>().swap(order_);
  std::vector<std::int16_t>().swap(labels_);
  cloud_ = nullptr;
  result_ = nullptr;
  cloud_size_ = 0;
  finite_count_ = 0;
  spacing_ = 0;
  inside_.clear();
  marked_.clear();
}

void CloudActor::setDrawBudget(std::size_t points, const PointCloud* cloud) {
  draw_budget_ = std::max<std::size_t>(points, 100000);
  if (!cloud || cloud != cloud_.get() || std::min(finite_count_, draw_budget_) == order_.size()) return;
  // What setCloud clears, kept across the rebuild (the labels follow the drawn points).
  auto inside = std::move(inside_);
  auto marked = std::move(marked_);
  const ColorMode mode = mode_;
  const bool lod = lod_;
  const auto result = result_;
  setCloud(cloud_);
  inside_ = std::move(inside);
  marked_ = std::move(marked);
  mode_ = mode;
  setResult(result);
  setLod(lod);
}

void CloudActor::setCloud(std::shared_ptr<const PointCloud> shared) {
  clear();
  if (!shared) return;
  cloud_ = std::move(shared);
  const PointCloud& cloud = *cloud_;
  cloud_size_ = cloud.size();
  order_ = drawnOrder(cloud, draw_budget_, finite_count_);
  view_begins_.clear();
  for (const auto& v : cloud.views) view_begins_.push_back(v.begin);
  const std::size_t n = order_.size();
  spacing_ = arealSpacing(cloud, order_);
  auto coords = vtkSmartPointer<vtkFloatArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(static_cast<vtkIdType>(n));
  float* dst = coords->GetPointer(0);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f& p = cloud.points[order_[k]];
    dst[3 * k] = p.x();
    dst[3 * k + 1] = p.y();
    dst[3 * k + 2] = p.z();
  }
  coords_ = coords;
  has_color_ = variedColours(cloud, order_);
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coords);
  // RGBA: VTK draws four unsigned bytes a point as they are, where three would
  // be converted into a new RGBA copy for each mapper (each piece).
  colors_ = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors_->SetNumberOfComponents(4);
  colors_->SetNumberOfTuples(static_cast<vtkIdType>(n));
  colors_->SetName("colors");
  {
    std::uint8_t* rgba = colors_->GetPointer(0);
    for (std::size_t k = 0; k < n; ++k) rgba[4 * k + 3] = 255;
  }
  // The pieces share the points and colours (one buffer each on the GPU: VTK
  // caches a buffer per data array); each has its own range of vertex cells.
  auto fences = std::make_shared<PieceFences>();
  std::size_t begin = 0;
  do {
    const std::size_t end = std::min(n, begin + kPiecePoints);
    auto piece = vtkSmartPointer<vtkPolyData>::New();
    piece->SetPoints(points);
    piece->SetVerts(vertexCells(begin, end));
    piece->GetPointData()->SetScalars(colors_);
    auto mapper = vtkSmartPointer<PieceMapper>::New();
    mapper->setPiece(fences, end == n);
    mapper->setBounds(coords->GetPointer(0), begin, end);
    auto actor = pointActor(piece, mapper);
    renderer_->AddActor(actor);
    pieces_.push_back(piece);
    piece_actors_.push_back(actor);
    begin = end;
  } while (begin < n);
  subset_ = vtkSmartPointer<vtkPolyData>::New();
  subset_->SetPoints(points);  // shared: the subset draws the first lod_count_ of them
  subset_->GetPointData()->SetScalars(colors_);
  lod_count_ = std::min<std::size_t>(n, 60000);
  rebuildLodCells();
  subset_actor_ = pointActor(subset_, vtkSmartPointer<vtkPolyDataMapper>::New());
  renderer_->AddActor(subset_actor_);
  up_ = -Eigen::Vector3d::UnitY();
  if (!has_color_ && mode_ == ColorMode::Rgb) mode_ = ColorMode::Height;
  updateColors();
  setLod(lod_);
  setVisible(visible_);
}

void CloudActor::setResult(std::shared_ptr<const edges::EdgeResult> result) {
  result_ = std::move(result);
  std::vector<std::int16_t>().swap(labels_);
  up_ = -Eigen::Vector3d::UnitY();
  if (result_ && !order_.empty()) labels_ = drawnLabels(result_->planes, order_, cloud_size_);
  // The largest plane is most often the table: its free-space side is up.
  if (result_ && !result_->planes.empty()) up_ = result_->planes.front().model.normal;
  if (coords_) updateColors();
}

int CloudActor::planeOf(std::size_t cloud_index) const {
  if (!result_) return -1;
  // Each plane's inliers are in point order.
  for (const auto& p : result_->planes)
    if (std::binary_search(p.inliers.begin(), p.inliers.end(), static_cast<std::uint32_t>(cloud_index))) return p.id;
  return -1;
}

void CloudActor::setColorMode(ColorMode mode) {
  mode_ = mode == ColorMode::Rgb && !has_color_ ? ColorMode::Height : mode;
  if (coords_) updateColors();
}

void CloudActor::updateColors() {
  const std::size_t n = order_.size();
  std::uint8_t* out = colors_->GetPointer(0);
  if (mode_ == ColorMode::Height) {
    const Eigen::Vector3f up = up_.cast<float>();
    const float* xyz = coords_->GetPointer(0);
    const auto height = [&](std::size_t k) {
      return up.x() * xyz[3 * k] + up.y() * xyz[3 * k + 1] + up.z() * xyz[3 * k + 2];
    };
    // Between the 1st and 99th percentile of an even subset (the first of the
    // shuffled order), so a few outliers do not flatten the ramp.
    std::vector<float> sorted(std::min<std::size_t>(n, 20000));
    for (std::size_t k = 0; k < sorted.size(); ++k) sorted[k] = height(k);
    std::sort(sorted.begin(), sorted.end());
    const float lo = sorted.empty() ? 0 : sorted[sorted.size() / 100];
    const float hi = sorted.empty() ? 1 : sorted[sorted.size() - 1 - sorted.size() / 100];
    const float span = std::max(hi - lo, 1e-6f);
    for (std::size_t k = 0; k < n; ++k) {
      const Rgb c = ramp((height(k) - lo) / span);
      out[4 * k] = c.r;
      out[4 * k + 1] = c.g;
      out[4 * k + 2] = c.b;
    }
  } else if (mode_ == ColorMode::Capture) {
    for (std::size_t k = 0; k < n; ++k) {
      // The last capture that begins at or before the point (none: the first).
      const auto after = std::upper_bound(view_begins_.begin(), view_begins_.end(), order_[k]);
      const int view = after == view_begins_.begin() ? 0 : static_cast<int>(after - view_begins_.begin()) - 1;
      const Rgb c = planeColor(view);
      out[4 * k] = c.r;
      out[4 * k + 1] = c.g;
      out[4 * k + 2] = c.b;
    }
  } else if (mode_ == ColorMode::Plane) {
    for (std::size_t k = 0; k < n; ++k) {
      const Rgb c = planeColor(labels_.empty() ? -1 : labels_[k]);
      out[4 * k] = c.r;
      out[4 * k + 1] = c.g;
      out[4 * k + 2] = c.b;
    }
  } else {
    // Read from the cloud: a copy in the drawn order would be 3 bytes a drawn point more.
    const std::vector<Rgb>& rgb = cloud_->colors;
    for (std::size_t k = 0; k < n; ++k) {
      const Rgb& c = rgb[order_[k]];
      out[4 * k] = c.r;
      out[4 * k + 1] = c.g;
      out[4 * k + 2] = c.b;
    }
  }
  if (inside_.size() == cloud_size_ && cloud_size_ > 0) {
    // Outside the box being set up: faded towards a neutral grey.
    for (std::size_t k = 0; k < n; ++k)
      if (!inside_[order_[k]])
        for (int c = 0; c < 3; ++c) out[4 * k + c] = static_cast<std::uint8_t>(0.25 * out[4 * k + c] + 0.75 * 70);
  }
  if (marked_.size() == cloud_size_ && cloud_size_ > 0) {
    const std::uint8_t mark[3] = {mark_colour_.r, mark_colour_.g, mark_colour_.b};
    for (std::size_t k = 0; k < n; ++k) {
      std::uint8_t* c = out + 4 * k;
      if (marked_[order_[k]]) {
        c[0] = mark[0], c[1] = mark[1], c[2] = mark[2];
      } else {
        // Dimmed, so that a thin stroke of marked points stands out of a bright part.
        for (int j = 0; j < 3; ++j) c[j] = static_cast<std::uint8_t>(c[j] * 0.55);
      }
    }
  }
  colors_->Modified();
  for (const auto& piece : pieces_) piece->Modified();
  subset_->Modified();
}

void CloudActor::setInsideMask(const std::vector<std::uint8_t>* inside) {
  if (inside)
    inside_ = *inside;
  else
    inside_.clear();
  if (coords_) updateColors();
}

void CloudActor::setMarkMask(const std::vector<std::uint8_t>* marked, Rgb colour) {
  if (marked)
    marked_ = *marked;
  else
    marked_.clear();
  mark_colour_ = colour;
  if (coords_) updateColors();
}

void CloudActor::setPointSize(double pixels) {
  if (!subset_actor_) return;
  for (const auto& a : piece_actors_) a->GetProperty()->SetPointSize(static_cast<float>(pixels));
  subset_actor_->GetProperty()->SetPointSize(static_cast<float>(pixels));
}

void CloudActor::setVisible(bool visible) {
  visible_ = visible;
  if (!subset_actor_) return;
  const std::size_t end = std::min(piece_end_, piece_actors_.size());
  for (std::size_t i = 0; i < piece_actors_.size(); ++i) {
    piece_actors_[i]->SetVisibility(visible && !lod_ && i >= piece_begin_ && i < end);
    if (auto* mapper = PieceMapper::SafeDownCast(piece_actors_[i]->GetMapper())) mapper->setLast(i + 1 == end);
  }
  subset_actor_->SetVisibility(visible && lod_);
}

Eigen::AlignedBox3d CloudActor::bounds() const {
  Eigen::AlignedBox3d box;
  if (!subset_ || order_.empty()) return box;
  const double* b = subset_->GetPoints()->GetBounds();  // cached by VTK until the points change
  box.extend(Eigen::Vector3d(b[0], b[2], b[4]));
  box.extend(Eigen::Vector3d(b[1], b[3], b[5]));
  return box;
}

void CloudActor::setPieceRange(std::size_t begin, std::size_t end) {
  piece_begin_ = begin;
  piece_end_ = end;
  setVisible(visible_);
}

void CloudActor::setLod(bool lod) {
  lod_ = lod;
  setVisible(visible_);
}

void CloudActor::setLodCount(std::size_t count) {
  count = std::clamp<std::size_t>(count, std::min<std::size_t>(order_.size(), 5000), order_.size());
  const double ratio = lod_count_ > 0 ? double(count) / double(lod_count_) : 2.0;
  if (ratio > 0.8 && ratio < 1.25) return;
  lod_count_ = count;
  rebuildLodCells();
}

void CloudActor::rebuildLodCells() {
  if (subset_) {
    subset_->SetVerts(vertexCells(0, lod_count_));
    subset_->Modified();
  }
}

}  // namespace seamline::app
