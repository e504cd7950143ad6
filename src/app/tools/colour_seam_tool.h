#pragma once
// Tools > Colour seam tool: the Colour seam dock, its ranges previewed live as a
// mask in the view and the 2D image, "pick colour" through the view or the
// image, Extract (Tools > Extract colour seam) and the path's tools, each one
// undo step, and Tools > Export path.
#include <cstdint>
#include <vector>

#include "app/tools/workbench_tool.h"

namespace seamline::app {

class ColourPanel;

class ColourSeamTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit ColourSeamTool(const ToolContext& context);
  QList<ToolAction> actions() override;
  QList<ToolDock> docks() override;
  void activate() override;
  void deactivate() override;
  ColourPanel* panel() { return panel_; }

  // The mask of the panel's ranges, recomputed and shown (what every edit does).
  void preview();
  // The mask last shown (for the tests) and how long its update took.
  const std::vector<std::uint8_t>& mask() const { return mask_; }
  double lastPreviewMs() const { return last_preview_ms_; }
  // "Export path": the dialog.
  void exportPath();

 private:
  void connectPanel();
  void connectPicking();
  void pickAt(qint64 index);

  ColourPanel* panel_ = nullptr;
  QDockWidget* dock_ = nullptr;
  QAction *toggle_ = nullptr, *extract_ = nullptr, *export_ = nullptr;
  std::vector<std::uint8_t> mask_;
  double last_preview_ms_ = 0;
};

}  // namespace seamline::app
