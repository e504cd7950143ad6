#include "app/view/torch_actor.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

#include "app/torch_check.h"

namespace seamline::app {

namespace {

constexpr unsigned char kClearRgb[3] = {225, 225, 225};
constexpr unsigned char kFlaggedRgb[3] = {235, 40, 40};
constexpr double kTorchRgb[3] = {0.55, 0.65, 0.8};
constexpr double kTorchFlaggedRgb[3] = {0.95, 0.2, 0.2};
constexpr int kAround = 24;  // facets around the torch

vtkSmartPointer<vtkActor> actorOf(vtkPolyData* data, bool cell_colours) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  mapper->SetScalarVisibility(cell_colours);
  mapper->SetScalarModeToUseCellData();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->PickableOff();
  return actor;
}

// The torch as TorchParams describes it, in the tool frame (z into the joint):
// rings at the nozzle's front and back and the body's end, closed at both ends.
vtkSmartPointer<vtkPolyData> torchMesh(const TorchParams& t) {
  const double a[3] = {t.tip_distance, t.tip_distance + t.nozzle_length,
                       t.tip_distance + t.nozzle_length + t.body_length};
  const double r[3] = {t.nozzle_radius, t.nozzle_radius, t.body_radius};
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (int ring = 0; ring < 3; ++ring)
    for (int k = 0; k < kAround; ++k) {
      const double phi = 2 * M_PI * k / kAround;
      points->InsertNextPoint(r[ring] * std::cos(phi), r[ring] * std::sin(phi), -a[ring]);
    }
  const vtkIdType front = points->InsertNextPoint(0, 0, -a[0]), back = points->InsertNextPoint(0, 0, -a[2]);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (int ring = 0; ring < 2; ++ring)
    for (int k = 0; k < kAround; ++k) {
      const vtkIdType k1 = (k + 1) % kAround;
      const vtkIdType quad[4] = {ring * kAround + k, ring * kAround + k1, (ring + 1) * kAround + k1,
                                 (ring + 1) * kAround + k};
      polys->InsertNextCell(4, quad);
    }
  for (int k = 0; k < kAround; ++k) {
    const vtkIdType k1 = (k + 1) % kAround;
    const vtkIdType cap0[3] = {front, k1, k}, cap1[3] = {back, 2 * kAround + k, 2 * kAround + k1};
    polys->InsertNextCell(3, cap0);
    polys->InsertNextCell(3, cap1);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

}  // namespace

TorchActor::TorchActor(vtkRenderer* renderer) : renderer_(renderer) {}

TorchActor::~TorchActor() {
  for (auto* a : {path_.Get(), axes_.Get(), torch_.Get()})
    if (a) renderer_->RemoveActor(a);
}

void TorchActor::show(const SeamTorch* seam, int pose, const TorchParams& torch) {
  for (auto* a : {path_.Get(), axes_.Get(), torch_.Get()})
    if (a) renderer_->RemoveActor(a);
  path_ = axes_ = torch_ = nullptr;
  torch_flagged_ = false;
  flagged_axes_ = 0;
  if (!seam || seam->poses.empty()) return;
  const auto& poses = seam->poses;
  auto isFlagged = [&](int i) {
    const auto& f = seam->clearance.flagged;
    return seam->checked && std::find(f.begin(), f.end(), i) != f.end();
  };
  // The moves: the tool centre points in order; the axes: from each back along the torch.
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto path = vtkSmartPointer<vtkCellArray>::New(), axes = vtkSmartPointer<vtkCellArray>::New();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  path->InsertNextCell(static_cast<vtkIdType>(poses.size()));
  for (const auto& p : poses) path->InsertCellPoint(points->InsertNextPoint(p.position.data()));
  const double axis = torch.tip_distance + torch.nozzle_length;
  for (int i = 0; i < static_cast<int>(poses.size()); ++i) {
    const Eigen::Vector3d back = poses[i].position - axis * (poses[i].orientation * Eigen::Vector3d::UnitZ());
    const vtkIdType ends[2] = {i, points->InsertNextPoint(back.data())};
    axes->InsertNextCell(2, ends);
    const bool f = isFlagged(i);
    flagged_axes_ += f;
    colours->InsertNextTypedTuple(f ? kFlaggedRgb : kClearRgb);
  }
  auto pathData = vtkSmartPointer<vtkPolyData>::New();
  pathData->SetPoints(points);
  pathData->SetLines(path);
  path_ = actorOf(pathData, false);
  path_->GetProperty()->SetColor(1.0, 1.0, 1.0);
  path_->GetProperty()->SetLineWidth(2);
  auto axesData = vtkSmartPointer<vtkPolyData>::New();
  axesData->SetPoints(points);
  axesData->SetLines(axes);
  axesData->GetCellData()->SetScalars(colours);
  axes_ = actorOf(axesData, true);
  axes_->GetProperty()->SetLineWidth(2);
  const int at = std::clamp(pose, 0, static_cast<int>(poses.size()) - 1);
  torch_flagged_ = isFlagged(at);
  torch_ = actorOf(torchMesh(torch), false);
  const double* rgb = torch_flagged_ ? kTorchFlaggedRgb : kTorchRgb;
  torch_->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  torch_->GetProperty()->SetOpacity(0.65);  // the seam and the part stay visible through it
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  const Eigen::Matrix3d frame = poses[static_cast<std::size_t>(at)].frame();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) m->SetElement(row, col, frame(row, col));
    m->SetElement(row, 3, poses[static_cast<std::size_t>(at)].position[row]);
  }
  torch_->SetUserMatrix(m);
  for (auto* a : {path_.Get(), axes_.Get(), torch_.Get()}) {
    a->SetVisibility(visible_);
    renderer_->AddActor(a);
  }
}

void TorchActor::setVisible(bool visible) {
  visible_ = visible;
  for (auto* a : {path_.Get(), axes_.Get(), torch_.Get()})
    if (a) a->SetVisibility(visible);
}

bool TorchActor::torchShown() const { return torch_ && torch_->GetVisibility(); }

Eigen::Matrix4d TorchActor::torchPlacement() const {
  Eigen::Matrix4d out = Eigen::Matrix4d::Identity();
  if (!torch_) return out;
  vtkMatrix4x4* m = torch_->GetUserMatrix();
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) out(row, col) = m->GetElement(row, col);
  return out;
}

}  // namespace seamline::app
