#pragma once
// The calibration YAML (docs/file-formats.md): the sensor-to-robot transform
// C_t = s R C_k + T and, when written by `calibrate`, the per-pair table.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "core/types.h"

namespace seamline::calib {

struct PairResidual {
  Eigen::Vector3d sensor = Eigen::Vector3d::Zero();
  Eigen::Vector3d robot = Eigen::Vector3d::Zero();
  Eigen::Vector3d transformed = Eigen::Vector3d::Zero();
  double error = 0;                                         // m, |transformed - robot|
  Eigen::Vector3d percent_error = Eigen::Vector3d::Zero();  // |(C_t - C_r) / C_r| x 100 per axis (the paper's)
  // error / span x 100: the paper's per-axis figure explodes where a robot
  // coordinate is near 0 (0.47 mm read as 86 %); this one does not.
  double percent_of_span = 0;
  double leave_one_out_error = 0;  // m, predicted from the other pairs
  bool suspicious = false;         // residual far above the rest
  // The pair's weight in the fit; 0: left out by the operator (shown, not used:
  // neither in the fit nor in rms, span, the leave-one-out flags or warnings).
  double weight = 1.0;
  bool used() const { return weight > 0; }
};

struct CalibrationFile {
  SimilarityTransform transform;
  double rms = 0;   // m, sqrt(sum w error^2 / sum w): the pairs with a weight above 0
  double span = 0;  // m, the largest distance between two robot control points used
  std::vector<PairResidual> pairs;
  std::vector<std::string> warnings;
  // The YAML's `kind`: empty for `calibrate`'s sensor-to-robot map, eye_to_hand
  // (also one: the fixed camera in the base) or eye_in_hand (the camera in the
  // flange frame, which maps a capture into the flange: no sensor-to-robot map).
  std::string kind;
};

// Throws Error naming the file and the problem (missing keys, a rotation that
// is not a rotation, a non-positive scale, an eye-in-hand file).
CalibrationFile readCalibrationFile(const std::string& path);
CalibrationFile parseCalibrationText(const std::string& text, const std::string& name);
// The same for a file of any kind, eye-in-hand too (the hand-eye reader's).
CalibrationFile parseCalibrationTextAnyKind(const std::string& text, const std::string& name);
void writeCalibrationFile(const CalibrationFile& calibration, const std::string& path);
std::string formatCalibrationYaml(const CalibrationFile& calibration);

}  // namespace seamline::calib
