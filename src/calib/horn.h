#pragma once
// Sensor-to-robot calibration: Horn's closed-form absolute orientation with unit
// quaternions (J. Opt. Soc. Am. A 4(4), 1987), C_t = s R C_k + T, plus the
// residual report the method paper printed and a leave-one-out check.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "calib/calibration_file.h"
#include "core/types.h"

namespace seamline::calib {

struct PointPair {
  Eigen::Vector3d sensor = Eigen::Vector3d::Zero();  // C_k, m
  Eigen::Vector3d robot = Eigen::Vector3d::Zero();   // C_r, m
  double weight = 1.0;
};

struct CalibrationOptions {
  bool estimate_scale = false;  // rigid (s = 1) by default
  // A pair is flagged when its leave-one-out error exceeds this many times the
  // median of the others and suspicious_min_error.
  double suspicious_factor = 3.0;
  double suspicious_min_error = 0.001;  // m
};

// The transform minimising sum w |s R sensor + T - robot|^2. Throws Error for
// fewer than 3 pairs, non-finite numbers, coincident or collinear points.
SimilarityTransform solveHorn(const std::vector<PointPair>& pairs, bool estimate_scale);

// solveHorn plus the residual table, the leave-one-out errors, warnings for nearly
// degenerate layouts and for pairs that stand far above the rest.
CalibrationFile calibrate(const std::vector<PointPair>& pairs, const CalibrationOptions& options);

// Calibration pairs CSV: xs,ys,zs,xr,yr,zr[,weight] per row; an optional header
// row; '#' comment lines. Throws Error with the line for anything else.
std::vector<PointPair> parsePairsCsv(const std::string& text, const std::string& name);
std::vector<PointPair> readPairsCsv(const std::string& path);
// The same CSV with a header row, metres with 9 decimals (a nanometre: reading
// it back gives the pairs within 1e-9 m), the weight column only when a weight is not 1.
std::string formatPairsCsv(const std::vector<PointPair>& pairs);
void writePairsCsv(const std::vector<PointPair>& pairs, const std::string& path);  // atomically

// The JSON report with exactly the keys of the design document.
std::string calibrationJson(const CalibrationFile& calibration);
// The residual table as text for a person.
std::string residualTable(const CalibrationFile& calibration);

}  // namespace seamline::calib
