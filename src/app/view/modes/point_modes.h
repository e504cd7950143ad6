#pragma once
// Modes whose clicks take points of the cloud: adding a line by two clicks
// (Edit > Add line), and one point for a tool that asked for it (the colour
// tool's pick, the calibration's sensor point). The cursor is a cross; Esc
// cancels.
#include <optional>

#include "app/view/modes/interaction_mode.h"

namespace seamline::app {

class AddLineMode : public InteractionMode {
 public:
  explicit AddLineMode(ModeHost* host);
  void click(const QPoint& pixel, bool ctrl) override;
  void cancel() override;

 private:
  std::optional<Eigen::Vector3d> first_;
};

class PickMode : public InteractionMode {
 public:
  PickMode(ModeHost* host, PickPurpose purpose, const QString& prompt);
  PickPurpose purpose() const { return purpose_; }
  void click(const QPoint& pixel, bool ctrl) override;
  void cancel() override;

 private:
  PickPurpose purpose_;
};

}  // namespace seamline::app
