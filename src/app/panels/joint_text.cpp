#include "app/panels/joint_text.h"

#include <QObject>
#include <QStringList>

namespace seamline::app {

namespace {
QString mm(double metres) { return QString::number(metres * 1000, 'f', 1); }
}  // namespace

QString jointText(const edit::EditableLine& line) {
  if (line.drawn()) return {};
  switch (line.joint) {
    case JointKind::Fillet: return QObject::tr("fillet");
    case JointKind::InsideCorner: return QObject::tr("inside corner");
    case JointKind::OutsideCorner: return QObject::tr("outside corner");
    case JointKind::Lap: return QObject::tr("lap");
    case JointKind::Butt: return QObject::tr("butt");
    case JointKind::Groove: return QObject::tr("groove");
  }
  return {};
}

QString fitUpText(const edit::EditableLine& line) {
  if (line.drawn()) return {};
  const edges::FitUp& f = line.fitup;
  QStringList parts;
  if (f.gap > 0) parts << QObject::tr("gap %1 mm").arg(mm(f.gap));
  if (f.high_low > 0) parts << QObject::tr("high-low %1 mm").arg(mm(f.high_low));
  if (f.weld_metal > 0) parts << QObject::tr("weld %1 mm").arg(mm(f.weld_metal));
  if (f.tacks == 1) parts << QObject::tr("1 tack");
  if (f.tacks > 1) parts << QObject::tr("%1 tacks").arg(f.tacks);
  return parts.isEmpty() ? QObject::tr("clean") : parts.join(", ");
}

QString jointToolTip(const edit::EditableLine& line) {
  if (line.drawn()) return QObject::tr("Drawn by hand: no joint was measured");
  return QObject::tr(
             "Classified as %1, confidence %2 (0 to 1). Fit-up: the root gap, the high-low of "
             "the plates, the weld metal already in the root (its leg or bead size) and the tacks.")
      .arg(jointText(line))
      .arg(line.confidence, 0, 'f', 2);
}

}  // namespace seamline::app
