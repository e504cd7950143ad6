// Text and folder helpers shared by the capture dialog's source files.
#pragma once

#include <QDir>
#include <QObject>
#include <QStandardPaths>
#include <QString>
#include <cstdint>
#include <string>

#include "app/qt_text.h"

namespace seamline::app::capture_text {

inline QString framesText(std::uint64_t n) { return n == 1 ? QObject::tr("1 frame") : QObject::tr("%1 frames").arg(n); }

inline QString defaultCaptureFolder() {
  QString base = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  if (base.isEmpty()) base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return QDir(base).filePath("Seamline captures");
}

}  // namespace seamline::app::capture_text
