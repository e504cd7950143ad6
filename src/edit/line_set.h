#pragma once
// The lines the operator works with: the detected seams plus what the operator
// did to them (kept or not, a name, moved, deleted, drawn by hand), keyed by an
// identity that survives re-detection. Plain C++; changes are LineEdits
// (line_edit.h), which the workbench wraps as undo commands.
#include <Eigen/Core>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/lines_file.h"
#include "core/types.h"
#include "edges/edge_types.h"

namespace seamline::edit {

enum class LineSource { Detected, Hand };

// Hand-made lines get uids from here on, apart from the detection's.
constexpr int kHandUidBase = 1000000;

struct EditableLine {
  int uid = -1;  // detected: the detection's uid; hand: kHandUidBase + n
  LineSource source = LineSource::Detected;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();
  // Where the detection put the line (for a hand line made from a detected one,
  // where that one was): re-detection and session restore match on it.
  Eigen::Vector3d detected_p0 = Eigen::Vector3d::Zero(), detected_p1 = Eigen::Vector3d::Zero();
  bool edited = false;                // the operator moved it: p0, p1 differ from the detection's
  int origin = -1;                    // a hand line made from a detected line (split, merge): its uid
  std::array<int, 2> planes{-1, -1};  // plane ids of the detection (-1: none)
  std::array<Eigen::Vector3d, 2> normals{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // free-space side
  double angle_deg = 0;  // between the two planes' normals
  bool concave = false;
  bool kept = true;  // exported with "kept lines"
  std::string name;
  // What the detection says of the joint (edges::EdgeLine): its kind, fit-up
  // (root gap, high-low, weld metal, tacks) and confidence in [0, 1]; a drawn
  // line has none (confidence 0).
  JointKind joint = JointKind::Fillet;
  edges::FitUp fitup;
  double confidence = 0;

  double length() const { return (p1 - p0).norm(); }
  // No planes: drawn by hand between two points (not split or merged from a seam).
  bool drawn() const { return planes[0] < 0 && planes[1] < 0; }
  bool operator==(const EditableLine& o) const;  // every field, exactly
  bool operator!=(const EditableLine& o) const { return !(*this == o); }
};

class LineSet {
 public:
  const std::vector<EditableLine>& lines() const { return lines_; }
  // Detected lines the operator deleted: they stay deleted when the seams are detected again.
  const std::vector<EditableLine>& deleted() const { return deleted_; }
  std::size_t size() const { return lines_.size(); }
  bool empty() const { return lines_.empty(); }
  const EditableLine* find(int uid) const;
  // False when no line has that uid.
  bool setKept(int uid, bool kept);
  int nextHandUid() const { return next_hand_uid_; }
  bool operator==(const LineSet& o) const;

  // The lines of `result` (in its order: concave first, then by length) with what
  // the operator did to the same seams in `previous` (same uid): a deleted seam
  // stays deleted, an edited one keeps its edit (its planes follow the detection),
  // kept flags and names stay; hand-made lines stay. A new seam is kept when it is
  // concave (a weld candidate). An edited seam that is not found again becomes a
  // hand line and is listed in `unmatched`, not dropped.
  static LineSet fromDetection(const edges::EdgeResult& result, const LineSet& previous,
                               std::vector<EditableLine>* unmatched = nullptr);

  // A saved set (a session file's lines and deleted lines) over a fresh detection
  // of the same cloud: the saved seams are found again by where they were detected
  // (within `tolerance`), whatever their uids were, then as fromDetection.
  // `uids`, when given, receives saved uid -> uid in the result for the seams found again.
  static LineSet restore(const std::vector<EditableLine>& lines, const std::vector<EditableLine>& deleted,
                         int next_hand_uid, const edges::EdgeResult& fresh, std::vector<EditableLine>* unmatched,
                         double tolerance = 0.001, std::map<int, int>* uids = nullptr);

 private:
  friend class LineEdit;
  std::vector<EditableLine> lines_;
  std::vector<EditableLine> deleted_;
  int next_hand_uid_ = kHandUidBase;
};

// What the operator reads for a line: its number ("12") for a detected seam,
// "H3" for the third line made by hand (split, merge, add): the uids of hand
// lines start at kHandUidBase, which is no number to read.
std::string lineLabel(int uid);
// "concave", "convex", or "drawn" for a line drawn by hand without planes.
std::string lineKind(const EditableLine& line);

// Which lines an export writes.
enum class LineChoice { Kept, Concave, Selected, All };

// The lines file v1 of the chosen lines, in the sensor frame or, with `robot`,
// in the robot frame (what detect-edges --calibration writes). `selected` holds
// uids, used with LineChoice::Selected.
LinesFile toLinesFile(const LineSet& set, LineChoice choice, const std::vector<int>& selected,
                      const SimilarityTransform* robot);

}  // namespace seamline::edit
