#pragma once
// The View menu: camera presets and looking along a line, the cloud's colouring
// (menu and toolbar box), the point size, how many points are drawn at most,
// and which layers show.
#include <QList>

#include "app/tools/workbench_tool.h"

class QComboBox;
class QMenu;

namespace seamline::app {

enum class ColorMode;

class ViewTool : public WorkbenchTool {
  Q_OBJECT
 public:
  explicit ViewTool(const ToolContext& context);
  QList<ToolAction> actions() override;

 private:
  void createPresets();
  void createColouring();
  void createSizes();
  void createLayers();
  void setColour(ColorMode mode);
  void showColour(ColorMode shown);  // the actions and the toolbar box, as the view draws
  void cloudChanged();

  QList<ToolAction> actions_;
  QAction *rgb_ = nullptr, *height_ = nullptr, *plane_ = nullptr, *capture_ = nullptr, *look_ = nullptr;
  QComboBox* colour_ = nullptr;
};

}  // namespace seamline::app
