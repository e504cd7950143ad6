#pragma once
// The session file (.seamline): JSON with version, clouds, config, lines, paths,
// calibration, weld settings and camera (docs/file-formats.md). Reading validates everything
// and throws Error with a plain message; nothing is half-applied.
#include <QString>

#include <optional>
#include <string>
#include <vector>

#include "app/session.h"

namespace seamline::app {

struct SessionData {
  std::vector<CloudSource> clouds;  // absolute paths
  Config config;
  bool detected = false;  // the lines come from a detection (re-run on open)
  std::vector<edit::EditableLine> lines;
  std::vector<edit::EditableLine> deleted;  // detected lines the operator deleted
  int next_hand_uid = edit::kHandUidBase;
  std::vector<OrientedPath> paths;  // colour-seam paths
  std::optional<calib::CalibrationFile> calibration;
  QString calibration_path;
  WeldSettings weld;  // "weld": absent in sessions of older versions (the defaults then)
  CameraState camera;
  QString original_path;  // recovery files only: the session file it stands for ("original_path")
};

// Cloud paths are written relative to the session file's folder.
std::string formatSessionJson(const SessionData& data, const QString& session_path);
SessionData parseSessionJson(const std::string& text, const QString& session_path);

void writeSessionFile(const SessionData& data, const QString& path);  // atomically
SessionData readSessionFile(const QString& path);

// SHA-256 of a file, hex; throws Error when it cannot be read.
QByteArray fileSha256(const QString& path);

}  // namespace seamline::app
