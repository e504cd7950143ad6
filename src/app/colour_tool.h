#pragma once
// The colour seam tool's wiring: the panel's ranges previewed live as a mask in
// the view and the 2D image, "pick colour" through the view or the image,
// Extract and the path's tools through the workbench (undoable). Kept out of
// the main window, which only creates it.
#include <QObject>

#include <cstdint>
#include <vector>

class QAction;
class QDockWidget;
class QWidget;

namespace seamline::app {

class ColourPanel;
class SceneView;
class Workbench;

class ColourTool : public QObject {
  Q_OBJECT
 public:
  ColourTool(Workbench* workbench, SceneView* view, ColourPanel* panel, QDockWidget* dock, QAction* toggle,
             QWidget* dialog_parent);

  // The mask of the panel's ranges, recomputed and shown (what every edit does).
  void preview();
  // The mask last shown (for the tests) and how long its update took.
  const std::vector<std::uint8_t>& mask() const { return mask_; }
  double lastPreviewMs() const { return last_preview_ms_; }
  // "Export path": the dialog.
  void exportPath();

 private:
  void setOn(bool on);
  void pickAt(qint64 index);
  void trim(int end, double metres);

  Workbench* workbench_;
  SceneView* view_;
  ColourPanel* panel_;
  QDockWidget* dock_;
  QAction* toggle_;
  QWidget* parent_;
  std::vector<std::uint8_t> mask_;
  double last_preview_ms_ = 0;
};

}  // namespace seamline::app
