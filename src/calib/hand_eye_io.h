#pragma once
// The hand-eye files (docs/file-formats.md): the pose pairs CSV, the flange
// poses CSV, the hand-eye YAML (the calibration YAML with `kind`) and the JSON
// report, and the residual table for a person.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "calib/hand_eye.h"

namespace seamline::calib {

// Rows fx,fy,fz,fqw,fqx,fqy,fqz,tx,ty,tz,tqw,tqx,tqy,tqz (metres, unit
// quaternions w x y z); an optional header row; '#' comment lines. A quaternion
// whose length is not 1 within 1e-3 is an error (within, it is normalised).
// Throws Error naming the file and the line.
std::vector<PosePair> parsePosePairsCsv(const std::string& text, const std::string& name);
std::vector<PosePair> readPosePairsCsv(const std::string& path);
// Rows fx,fy,fz,fqw,fqx,fqy,fqz: the flange in the base, one per capture or image.
std::vector<Eigen::Isometry3d> parseFlangePosesCsv(const std::string& text, const std::string& name);
std::vector<Eigen::Isometry3d> readFlangePosesCsv(const std::string& path);
// The same CSVs with a header row, 9 decimals (a nanometre; 1e-9 of a quaternion).
std::string formatPosePairsCsv(const std::vector<PosePair>& pairs);
std::string formatFlangePosesCsv(const std::vector<Eigen::Isometry3d>& poses);

// One image of `handeye --images`: whether the board was found, and its pose.
struct BoardView {
  std::string image;  // the file
  bool found = false;
  std::string reason;                                        // why not, for the report
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();  // the board in the camera
  double reprojection_px = 0;                                // rms of the corners' reprojection
};

// The hand-eye YAML: the calibration YAML's keys (rotation, quaternion,
// translation, scale 1, rms) with kind, method, target and the per-pose table.
std::string formatHandEyeYaml(const HandEyeResult& result);
// The JSON report; `views` (may be empty) are the images' detections.
std::string handEyeJson(const HandEyeResult& result, const std::vector<PosePair>& pairs,
                        const std::vector<BoardView>& views, double total_ms);
// The residual table and the summary, for stdout.
std::string handEyeTable(const HandEyeResult& result);

// A hand-eye YAML read back: its setup and transform. Throws Error for a file
// that is not one (a fixed sensor's calibration has no `kind`).
struct HandEyeFile {
  HandEyeSetup setup = HandEyeSetup::EyeInHand;
  Eigen::Isometry3d hand_eye = Eigen::Isometry3d::Identity();
};
HandEyeFile parseHandEyeText(const std::string& text, const std::string& name);
HandEyeFile readHandEyeFile(const std::string& path);

}  // namespace seamline::calib
