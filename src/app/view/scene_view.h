#pragma once
// The 3D view (VTK 9 in a QVTKOpenGLNativeWidget): the cloud coloured by RGB,
// height or plane, the seams, corners, the sensor and robot frames and a scale
// bar. It observes the session and renders a level-of-detail subset of big
// clouds while the camera moves or the scene changes, the whole cloud once it
// stops. Clicking selects a line or shows a point's coordinates.
#include <QImage>
#include <QPoint>
#include <QTimer>
#include <QWidget>

#include <Eigen/Core>

#include <memory>

#include "app/session.h"
#include "app/view/cloud_actor.h"
#include "app/view/line_drag.h"
#include "app/view/picking.h"
#include "app/view/view_presets.h"

class QRubberBand;
class QVTKOpenGLNativeWidget;
class vtkRenderer;

namespace seamline::app {

enum class Layer { Cloud, Planes, Lines, Corners, Axes, Scale };

// What the next click on the cloud is for, when a tool asks for a point.
enum class PickPurpose { None, Colour, SensorPoint };

class SceneView : public QWidget {
  Q_OBJECT
 public:
  explicit SceneView(Session* session, QWidget* parent = nullptr);
  ~SceneView() override;

  void setColorMode(ColorMode mode);
  ColorMode colorMode() const;
  bool cloudHasColor() const;
  // A fixed point size, px; 0: automatic, from the cloud's spacing and the
  // zoom (the default: app/view/point_size.h).
  void setPointSize(double pixels);
  bool automaticPointSize() const { return fixed_point_px_ <= 0; }
  double pointSize() const { return point_px_; }  // the size drawn now, px
  // The most points the view draws (an even subset of a bigger cloud); applies
  // to the cloud shown now and the next ones.
  void setDrawBudget(std::size_t points);
  std::size_t drawBudget() const;
  // "Drawing an even N of M points ..." when the cloud is beyond the budget, else empty.
  QString drawnPointsNote() const;
  void setLayerVisible(Layer layer, bool visible);
  void applyPreset(ViewPreset preset);
  // Looks along the first selected line; false when nothing is selected.
  bool lookAlongSelection();

  CameraState cameraState() const;
  void setCameraState(const CameraState& camera);

  // Renders the whole cloud now (blocks for as long as that takes).
  void renderFull();
  // The camera stands still: the whole cloud, drawn in pieces across renders
  // when it has several (ProgressiveRender), else in one.
  // frame_ms: about how long each render may draw (0: the view's own 60 ms).
  void renderAtRest(double frame_ms = 0);
  // The screen shows the whole cloud (not the subset, no drawing in progress).
  bool wholeCloudShown() const;
  // Renders the last drawing at rest took (1: in one piece).
  int lastRestRenders() const;
  // The 3D view as the operator sees it at rest.
  QImage grabView();

  ScreenProjection projection() const;
  // Where a world point appears in this widget, in pixels (for tests and tools).
  QPoint screenPosition(const Eigen::Vector3d& world) const;
  // A click at `pixel` of this widget: selects the line there, else shows the point
  // (in the add-line mode: takes the point as an end of the new line).
  void clickAt(const QPoint& pixel, bool ctrl);

  // The next two clicks on the cloud draw a line (lineDrawn); Esc or cancelMode() stops.
  void startAddLine();
  // The next click on the cloud gives a point to a tool (toolPointPicked); Esc or
  // cancelMode() stops.
  void startPick(PickPurpose purpose, const QString& prompt);
  PickPurpose pickPurpose() const;
  // Back to selecting (Esc does it for the add-line and pick modes).
  void cancelMode();
  bool addingLine() const;
  // The line under `pixel` (within a few pixels), or -1: what a click would select.
  int lineAt(const QPoint& pixel) const;

  // The pass-through box: shown, placed, and the points outside it greyed.
  void setPassThroughBoxVisible(bool visible);
  void setPassThroughBox(const Eigen::AlignedBox3d& box);
  Eigen::AlignedBox3d passThroughBox() const;
  void setInsideMask(const std::vector<std::uint8_t>* inside);
  // The colour tool's live mask (null: none).
  void setMarkMask(const std::vector<std::uint8_t>* marked, Rgb colour);
  // The paths' glyph pairs drawn (for the tests).
  int pathGlyphCount() const;
  // The cloud's extent without its outliers (what the box starts from).
  Eigen::AlignedBox3d cloudBounds() const { return bounds_; }

  // Level of detail, for the benchmark and the tests.
  CloudActor* cloudActor() { return cloud_.get(); }
  void setInteracting(bool interacting);
  QVTKOpenGLNativeWidget* vtkWidget() { return widget_; }
  // For the tools' own actors (the torch): the scene's renderer, and a render
  // at the next idle moment once they changed.
  vtkRenderer* renderer() const;
  void requestRender();
  // Milliseconds of the last render and whether it drew the subset.
  double lastRenderMs() const { return last_render_ms_; }

 signals:
  void statusMessage(const QString& text);
  void pointPicked(const Eigen::Vector3d& point, int plane);
  // A drag ended: its edit, one undo step for the workbench to apply.
  void editFinished(const seamline::edit::LineEdit& edit);
  void lineDrawn(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1);
  void passThroughBoxChanged(const Eigen::AlignedBox3d& box);
  // A click for the tool that asked (startPick) at `pixel` of this widget: the
  // cloud point there and its index; -1 (and a NaN point) when there is none
  // (only for SensorPoint: a corner may lie where the sensor saw no point).
  void toolPointPicked(seamline::app::PickPurpose purpose, qint64 index, const Eigen::Vector3d& point,
                       const QPoint& pixel);

 private:
  void rebuildCloud();
  void updatePointSize();  // the fixed size, or the automatic one for the zoom now
  void rebuildDetection();
  void rebuildLines();
  void rebuildFrames();
  void rebuildPaths();
  const edit::LineSet& shownLines() const;
  class Host;
  void setUpRenderers();
  void connectInteraction();
  void timeRenders();
  // The interaction mode (modes/): one at a time, select by default.
  void setMode(std::unique_ptr<class InteractionMode> next, bool cancel_current);
  bool press(const struct MouseState& m);
  void drag(const struct MouseState& m);
  void release(const struct MouseState& m);
  void hover(const struct MouseState& m);
  bool eventFilter(QObject* watched, QEvent* event) override;
  void renderNow(bool lod);
  void resetClipping();
  void showSubsetThenSettle();
  double tubeRadius() const;
  Eigen::AlignedBox3d sceneBounds() const;

  struct Vtk;  // the VTK objects (kept out of this header)
  Session* session_;
  QVTKOpenGLNativeWidget* widget_;
  std::unique_ptr<Vtk> vtk_;
  std::unique_ptr<CloudActor> cloud_;
  std::unique_ptr<class ProgressiveRender> progressive_;
  std::unique_ptr<class LinesActor> lines_;
  std::unique_ptr<class PlanesActor> planes_;
  std::unique_ptr<class EditHandles> handles_;
  std::unique_ptr<class PassThroughBox> box_;
  std::unique_ptr<class PathActor> paths_;
  std::unique_ptr<Host> host_;
  class ModeHost* mode_host_ = nullptr;  // host_, for the modes (Host is complete in scene_view.cpp only)
  std::unique_ptr<class InteractionMode> mode_, retired_;
  QRubberBand* band_ = nullptr;
  QTimer lod_render_, settle_render_;
  bool interacting_ = false;
  bool camera_moved_ = false;  // by the operator, since the last preset
  bool had_lines_ = false;
  bool layers_[6] = {true, false, true, true, true, true};  // the planes' patches off at first
  double last_render_ms_ = 0;
  double fixed_point_px_ = 0;  // 0: automatic
  double point_px_ = 2;
  Eigen::AlignedBox3d bounds_;
};

}  // namespace seamline::app
