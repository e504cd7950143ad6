#include "app/panels/lines_model.h"

#include <QColor>

#include "app/panels/joint_text.h"
#include "app/qt_text.h"
#include "app/seam_paths.h"
#include "app/view/lines_actor.h"

namespace seamline::app {

namespace {
QColor color(const double* rgb) { return QColor::fromRgbF(rgb[0], rgb[1], rgb[2]); }
}  // namespace

LinesModel::LinesModel(Session* session, QObject* parent) : QAbstractTableModel(parent), session_(session) {
  auto reset = [this] {
    beginResetModel();
    endResetModel();
  };
  connect(session_, &Session::linesChanged, this, reset);
  connect(session_, &Session::pathsChanged, this, reset);
}

int LinesModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : lineRows() + static_cast<int>(session_->paths().size());
}

int LinesModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

int LinesModel::rowOf(int uid) const {
  const auto& lines = session_->lines().lines();
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].uid == uid) return static_cast<int>(i);
  return -1;
}

int LinesModel::rowOfPath(int id) const {
  const auto& paths = session_->paths();
  for (std::size_t i = 0; i < paths.size(); ++i)
    if (paths[i].id == id) return lineRows() + static_cast<int>(i);
  return -1;
}

QVariant LinesModel::pathData(const OrientedPath& p, int c, int role) const {
  if (role == PathIdRole) return p.id;
  if (role == UidRole) return -1;
  if (c == Clearance) return clearanceData(pathSeamKey(p.id), role);
  if (role == Qt::CheckStateRole && c == Keep) return p.kept ? Qt::Checked : Qt::Unchecked;
  if (role == Qt::TextAlignmentRole && (c == Id || c == Length)) return int(Qt::AlignRight | Qt::AlignVCenter);
  if (role == Qt::ToolTipRole && (c == Kind || c == Type))
    return isCurve(p) ? tr("A curved seam of a pipe and a plate (%1), %2 samples: trim, reverse or delete it in the "
                           "inspector")
                            .arg(QString::fromStdString(p.kind))
                            .arg(p.points.size())
                      : tr("A colour-marked seam (a marker blob), %1 samples: edit it in the inspector or the colour "
                           "tool")
                            .arg(p.points.size());
  const Eigen::Vector3d start = p.points.empty() ? Eigen::Vector3d::Zero() : p.points.front().position;
  const Eigen::Vector3d end = p.points.empty() ? Eigen::Vector3d::Zero() : p.points.back().position;
  if (role == SortRole) {
    switch (c) {
      case Keep: return p.kept;
      case Id: return edit::kHandUidBase * 2 + p.id;  // after the lines
      case Kind: return QString::fromStdString(pathKind(p));
      case Type: return true;  // a seam to weld: shown with "concave only"
      case Length: return pathLength(p.points);
      case Start: return start.x();
      case End: return end.x();
      default: return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  switch (c) {
    case Id: return QString::fromStdString(pathLabel(p));
    case Kind: return tr(pathKind(p).c_str());
    case Type: return isCurve(p) ? tr("curve") : tr("colour");
    case Length: return QString::number(pathLength(p.points) * 1000, 'f', 1);
    case Start: return mmPoint(start);
    case End: return mmPoint(end);
    default: return {};
  }
}

void LinesModel::setClearance(std::map<int, ClearanceCell> cells) {
  clearance_ = std::move(cells);
  if (rowCount() > 0) emit dataChanged(index(0, Clearance), index(rowCount() - 1, Clearance));
}

QVariant LinesModel::clearanceData(int uid, int role) const {
  const auto it = clearance_.find(uid);
  if (it == clearance_.end()) return role == SortRole ? QVariant(1e30) : QVariant();
  const ClearanceCell& cell = it->second;
  switch (role) {
    case Qt::DisplayRole: return cell.text;
    case Qt::ToolTipRole: return cell.tip;
    case SortRole: return cell.nearest_m;
    case Qt::TextAlignmentRole: return int(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::BackgroundRole: return cell.flagged ? QVariant(QColor(255, 205, 205)) : QVariant();
    case Qt::ForegroundRole: return cell.flagged ? QVariant(QColor(150, 0, 0)) : QVariant();
    default: return {};
  }
}

QVariant LinesModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  if (index.row() >= lineRows())
    return pathData(session_->paths()[static_cast<std::size_t>(index.row() - lineRows())], index.column(), role);
  const edit::EditableLine& l = session_->lines().lines()[static_cast<std::size_t>(index.row())];
  if (role == UidRole) return l.uid;
  if (role == PathIdRole) return -1;
  const int c = index.column();
  if (role == Qt::CheckStateRole && c == Keep) return l.kept ? Qt::Checked : Qt::Unchecked;
  if (role == Qt::DecorationRole && c == Type) return color(l.concave ? SeamColors::concave : SeamColors::convex);
  if (c == Clearance) return clearanceData(l.uid, role);
  if (role == Qt::TextAlignmentRole && (c == Id || c == Length || c == Angle))
    return int(Qt::AlignRight | Qt::AlignVCenter);
  if (role == Qt::ToolTipRole && c == Type)
    return l.drawn()   ? tr("Drawn by hand between two points (no planes)")
           : l.concave ? tr("Concave: an inside corner, a weld candidate")
                       : tr("Convex: an outside edge");
  if (role == Qt::ToolTipRole && (c == Joint || c == FitUp)) return jointToolTip(l);
  if (role == SortRole) {
    switch (c) {
      case Keep: return l.kept;
      case Id: return l.uid;
      case Kind: return QStringLiteral("line");
      case Type: return l.concave;
      case Joint: return jointText(l);
      case FitUp: return l.fitup.gap + l.fitup.high_low + l.fitup.weld_metal + 0.001 * l.fitup.tacks;
      case Length: return l.length();
      case Angle: return l.angle_deg;
      case Start: return l.p0.x();
      case End: return l.p1.x();
      default: return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  switch (c) {
    case Id: return QString::fromStdString(edit::lineLabel(l.uid));
    case Kind: return tr("line");
    case Type: return tr(edit::lineKind(l).c_str());
    case Joint: return jointText(l);
    case FitUp: return fitUpText(l);
    case Length: return QString::number(l.length() * 1000, 'f', 1);
    case Angle: return QString::number(l.angle_deg, 'f', 1);
    case Start: return mmPoint(l.p0);
    case End: return mmPoint(l.p1);
    default: return {};
  }
}

QVariant LinesModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case Keep: return tr("Only kept lines are exported with \"kept lines\"");
      case Id:
        return tr(
            "The seam's number; a line's stays when the seams are detected again (H1, H2...: lines made by hand; "
            "C1, C2...: curved seams; P1, P2...: colour paths)");
      case Kind: return tr("line; circle or ellipse (a pipe on a plate); path (a colour-marked seam)");
      case Joint:
        return tr("The kind of joint the detection found: fillet (T), inside or outside corner, lap, butt, groove");
      case FitUp: return tr("Root gap, high-low, weld metal already in the root, tacks (mm), as measured");
      case Angle: return tr("Angle between the two planes' free-space normals");
      case Clearance:
        return tr(
            "How near the torch comes to the part along the seam (Poses > Check clearance); red: nearer "
            "than the clearance");
      case Start: return tr("First endpoint, mm, in the sensor frame");
      case End: return tr("Second endpoint, mm, in the sensor frame");
      default: return {};
    }
  }
  if (role != Qt::DisplayRole) return {};
  switch (section) {
    case Keep: return tr("Keep");
    case Id: return tr("Seam");
    case Kind: return tr("Kind");
    case Type: return tr("Type");
    case Joint: return tr("Joint");
    case FitUp: return tr("Fit-up");
    case Length: return tr("Length mm");
    case Angle: return tr("Angle \u00b0");
    case Clearance: return tr("Clearance");
    case Start: return tr("Start (x, y, z mm)");
    case End: return tr("End (x, y, z mm)");
    default: return {};
  }
}

Qt::ItemFlags LinesModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.column() == Keep) f |= Qt::ItemIsUserCheckable;
  return f;
}

bool LinesModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::CheckStateRole || index.column() != Keep) return false;
  const int path = data(index, PathIdRole).toInt();
  if (path >= 0)
    emit pathKeepRequested(path, value.toInt() == Qt::Checked);
  else
    emit keepRequested(data(index, UidRole).toInt(), value.toInt() == Qt::Checked);
  return true;  // the session's linesChanged refreshes the row
}

void LinesFilter::setConcaveOnly(bool on) {
  concave_only_ = on;
  invalidateFilter();
}

void LinesFilter::setMinLengthMm(double mm) {
  min_length_mm_ = mm;
  invalidateFilter();
}

bool LinesFilter::filterAcceptsRow(int row, const QModelIndex& parent) const {
  const QModelIndex type = sourceModel()->index(row, LinesModel::Type, parent);
  const QModelIndex length = sourceModel()->index(row, LinesModel::Length, parent);
  if (concave_only_ && !sourceModel()->data(type, LinesModel::SortRole).toBool()) return false;
  return sourceModel()->data(length, LinesModel::SortRole).toDouble() * 1000 >= min_length_mm_;
}

}  // namespace seamline::app
