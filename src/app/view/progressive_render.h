#pragma once
// The whole cloud drawn at rest in pieces, a few a render, with the event loop
// running between the renders: a million points take 250 ms to draw on Mesa's
// software renderer, and the view must not stop taking input for that long
// (issue 26). The screen keeps the last picture (the subset's) until the whole
// one is drawn, so the operator never sees a half-drawn cloud: the cloud's
// renderer accumulates the pieces without clearing (their depths kept between
// renders), and the other renderers (seams, handles, the axes marker) draw over
// them in the last render only.
// Input abandons it: the camera moves, and the subset is drawn again.
#include <QElapsedTimer>
#include <QTimer>
#include <cstddef>
#include <functional>
#include <vector>

#include <vtkSmartPointer.h>

class QWidget;
class vtkCallbackCommand;
class vtkRenderWindow;
class vtkRenderer;

namespace seamline::app {

class CloudActor;

class ProgressiveRender {
 public:
  // `cloud_renderer` draws `cloud` and clears the frame; every other renderer of
  // `window` draws after it with the depth it left. `surface` shows the frames.
  ProgressiveRender(QWidget* surface, vtkRenderWindow* window, vtkRenderer* cloud_renderer, CloudActor* cloud);
  ~ProgressiveRender();

  // Starts drawing the whole cloud, about `frame_ms` of drawing a render (the
  // first render now, the others from the event loop). False, with nothing
  // drawn, when the cloud is one piece: one render draws it.
  bool start(double frame_ms);
  // Stops a drawing in progress. The screen keeps its picture until the next
  // render ends (renderEnded), so the caller renders next.
  void abandon();
  // From the window's start-of-render observer: a render of someone else's
  // (a VTK widget's, during its own interaction) abandons a drawing in pieces;
  // true when it did.
  bool renderStarting() {
    if (!active_ || own_render_) return false;
    abandon();
    return true;
  }
  // From the window's end-of-render observer: shows a render made outside a
  // drawing in pieces after an abandoned one.
  void renderEnded();
  bool active() const { return active_; }

  // Called when the whole cloud is on the screen: the drawing's total time and
  // its longest render (the longest stretch without input), ms.
  std::function<void(double total_ms, double longest_ms)> finished;
  // Called when it gives up on its own (the cloud or the window changed under
  // it): the caller renders again, which shows the screen again.
  std::function<void()> gaveUp;
  // Renders of the last finished drawing (1 when it was not drawn in pieces).
  int lastRenders() const { return last_renders_; }

 private:
  void drawNext();
  void restore();
  void holdScreen(bool hold);
  void keepDepth();
  void putDepthBack();
  void giveUp();

  QWidget* surface_;
  vtkRenderWindow* window_;
  vtkRenderer* cloud_renderer_;
  CloudActor* cloud_;
  QTimer next_;
  QElapsedTimer total_;
  std::vector<vtkSmartPointer<vtkRenderer>> held_back_;  // renderers drawn in the last render only
  // The render window keeps its colours from one render to the next, not its
  // depths: they are kept here and put back before the next piece is drawn.
  std::vector<float> depth_;
  vtkSmartPointer<vtkCallbackCommand> restore_depth_;
  bool active_ = false;
  bool screen_held_ = false;
  bool own_render_ = false;
  std::size_t pieces_ = 0;  // the cloud's pieces when the drawing started
  std::size_t drawn_ = 0;   // pieces drawn so far
  int renders_ = 0, last_renders_ = 0;
  double frame_ms_ = 60;
  double ms_per_piece_ = 0;  // measured; 0 until the first render
  double longest_ms_ = 0;
};

}  // namespace seamline::app
