#pragma once
// The session's seams as a table: the lines, then the paths (curved edge seams
// and colour paths, app/seam_paths.h). Keep, id, kind (line, circle, ellipse,
// path), type, joint and fit-up (what the
// detection measured), length (mm), angle between the planes (deg), the torch's
// clearance (once checked: the Poses tool sets it), endpoints (mm). Checking "keep" asks for an undoable change;
// the model itself only reflects the session.
#include <QAbstractTableModel>
#include <QSortFilterProxyModel>

#include <functional>
#include <map>

#include "app/session.h"

namespace seamline::app {

// One seam's torch clearance as the table shows it.
struct ClearanceCell {
  QString text;             // "nearest 0.2 mm; 23 of 27 poses nearer than 5.0 mm", "nearest 12.0 mm"
  QString tip;              // the suggestion, or why there are no poses
  bool flagged = false;     // some pose is nearer than the clearance
  double nearest_m = 1e30;  // for sorting
};

class LinesModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Keep, Id, Kind, Type, Joint, FitUp, Length, Angle, Clearance, Start, End, ColumnCount };
  static constexpr int UidRole = Qt::UserRole + 1;
  static constexpr int SortRole = Qt::UserRole + 2;
  // A path row's path id (-1 on a line row, whose UidRole is its uid; a path
  // row's UidRole is -1).
  static constexpr int PathIdRole = Qt::UserRole + 3;

  explicit LinesModel(Session* session, QObject* parent = nullptr);
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;

  int rowOf(int uid) const;
  int rowOfPath(int id) const;
  // The clearance column, by line uid (empty: not checked; a line not in it shows nothing).
  void setClearance(std::map<int, ClearanceCell> cells);

 signals:
  void keepRequested(int uid, bool kept);
  void pathKeepRequested(int id, bool kept);

 private:
  Session* session_;
  QVariant clearanceData(int uid, int role) const;
  QVariant pathData(const OrientedPath& path, int column, int role) const;
  int lineRows() const { return static_cast<int>(session_->lines().size()); }
  std::map<int, ClearanceCell> clearance_;
};

// "Concave only" and "hide shorter than".
class LinesFilter : public QSortFilterProxyModel {
  Q_OBJECT
 public:
  using QSortFilterProxyModel::QSortFilterProxyModel;
  void setConcaveOnly(bool on);
  void setMinLengthMm(double mm);

 protected:
  bool filterAcceptsRow(int row, const QModelIndex& parent) const override;

 private:
  bool concave_only_ = false;
  double min_length_mm_ = 0;
};

}  // namespace seamline::app
