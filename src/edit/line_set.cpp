#include "edit/line_set.h"

#include <algorithm>
#include <map>
#include <optional>

namespace seamline::edit {

bool EditableLine::operator==(const EditableLine& o) const {
  return uid == o.uid && source == o.source && p0 == o.p0 && p1 == o.p1 && detected_p0 == o.detected_p0 &&
         detected_p1 == o.detected_p1 && edited == o.edited && origin == o.origin && planes == o.planes &&
         normals[0] == o.normals[0] && normals[1] == o.normals[1] && angle_deg == o.angle_deg && concave == o.concave &&
         kept == o.kept && name == o.name && joint == o.joint && fitup.gap == o.fitup.gap &&
         fitup.high_low == o.fitup.high_low && fitup.weld_metal == o.fitup.weld_metal && fitup.tacks == o.fitup.tacks &&
         confidence == o.confidence;
}

bool LineSet::operator==(const LineSet& o) const {
  return lines_ == o.lines_ && deleted_ == o.deleted_ && next_hand_uid_ == o.next_hand_uid_;
}

const EditableLine* LineSet::find(int uid) const {
  for (const auto& l : lines_)
    if (l.uid == uid) return &l;
  return nullptr;
}

bool LineSet::setKept(int uid, bool kept) {
  for (auto& l : lines_)
    if (l.uid == uid) {
      l.kept = kept;
      return true;
    }
  return false;
}

namespace {

EditableLine fromDetected(const edges::EdgeLine& d, const edges::EdgeResult& result) {
  EditableLine l;
  l.uid = d.uid;
  l.p0 = l.detected_p0 = d.p0;
  l.p1 = l.detected_p1 = d.p1;
  l.planes = d.planes;
  for (int k = 0; k < 2; ++k)
    for (const auto& p : result.planes)
      if (p.id == d.planes[k]) l.normals[k] = p.model.normal;
  l.angle_deg = d.angle_deg;
  l.concave = d.concave;
  l.kept = d.concave;
  l.joint = d.joint;
  l.fitup = d.fitup;
  l.confidence = d.confidence;
  return l;
}

const EditableLine* byUid(const std::vector<EditableLine>& lines, int uid) {
  for (const auto& l : lines)
    if (l.uid == uid) return &l;
  return nullptr;
}

}  // namespace

LineSet LineSet::fromDetection(const edges::EdgeResult& result, const LineSet& previous,
                               std::vector<EditableLine>* unmatched) {
  LineSet set;
  set.next_hand_uid_ = previous.next_hand_uid_;
  set.lines_.reserve(result.lines.size() + previous.lines_.size());
  std::vector<int> found;
  for (const auto& d : result.lines) {
    found.push_back(d.uid);
    EditableLine fresh = fromDetected(d, result);
    if (const EditableLine* gone = byUid(previous.deleted_, d.uid)) {
      EditableLine record = *gone;
      record.detected_p0 = fresh.detected_p0;
      record.detected_p1 = fresh.detected_p1;
      set.deleted_.push_back(record);
      continue;
    }
    const EditableLine* before = byUid(previous.lines_, d.uid);
    if (before && before->source == LineSource::Detected) {
      if (before->edited) {
        // The operator's geometry stays; what the detection knows follows it.
        EditableLine kept = *before;
        kept.detected_p0 = fresh.detected_p0;
        kept.detected_p1 = fresh.detected_p1;
        kept.planes = fresh.planes;
        kept.normals = fresh.normals;
        kept.angle_deg = fresh.angle_deg;
        kept.concave = fresh.concave;
        kept.joint = fresh.joint;
        kept.fitup = fresh.fitup;
        kept.confidence = fresh.confidence;
        fresh = kept;
      } else {
        fresh.kept = before->kept;
        fresh.name = before->name;
      }
    }
    set.lines_.push_back(std::move(fresh));
  }
  for (const auto& l : previous.lines_) {
    if (l.source == LineSource::Hand) {
      set.lines_.push_back(l);
    } else if (l.edited && std::find(found.begin(), found.end(), l.uid) == found.end()) {
      // Edited by the operator, but the seam is gone: kept as a hand line, and said.
      EditableLine orphan = l;
      orphan.source = LineSource::Hand;
      orphan.origin = l.uid;
      orphan.uid = set.next_hand_uid_++;
      orphan.planes = {-1, -1};
      if (unmatched) unmatched->push_back(orphan);
      set.lines_.push_back(orphan);
    }
  }
  return set;
}

LineSet LineSet::restore(const std::vector<EditableLine>& lines, const std::vector<EditableLine>& deleted,
                         int next_hand_uid, const edges::EdgeResult& fresh, std::vector<EditableLine>* unmatched,
                         double tolerance, std::map<int, int>* uids) {
  // The saved uid of each detected seam, found again by where it was detected.
  auto sameSeam = [tolerance](const EditableLine& s, const edges::EdgeLine& d) {
    return ((s.detected_p0 - d.p0).norm() < tolerance && (s.detected_p1 - d.p1).norm() < tolerance) ||
           ((s.detected_p0 - d.p1).norm() < tolerance && (s.detected_p1 - d.p0).norm() < tolerance);
  };
  LineSet previous;
  previous.next_hand_uid_ = std::max(next_hand_uid, kHandUidBase);
  std::vector<char> taken(fresh.lines.size(), 0);
  auto remap = [&](EditableLine s) -> std::optional<EditableLine> {
    if (s.source == LineSource::Hand) {
      if (uids) (*uids)[s.uid] = s.uid;
      return s;
    }
    for (std::size_t i = 0; i < fresh.lines.size(); ++i)
      if (!taken[i] && sameSeam(s, fresh.lines[i])) {
        taken[i] = 1;
        if (uids) (*uids)[s.uid] = fresh.lines[i].uid;
        s.uid = fresh.lines[i].uid;
        return s;
      }
    return std::nullopt;
  };
  for (const auto& s : deleted)
    if (auto r = remap(s)) previous.deleted_.push_back(*r);
  for (const auto& s : lines) {
    if (auto r = remap(s)) {
      previous.lines_.push_back(*r);
    } else if (s.edited) {
      // Gone from the detection: fromDetection turns it into a hand line and lists it.
      EditableLine orphan = s;
      orphan.uid = -1 - static_cast<int>(previous.lines_.size());
      previous.lines_.push_back(orphan);
    } else if (unmatched) {
      unmatched->push_back(s);
    }
  }
  return fromDetection(fresh, previous, unmatched);
}

std::string lineLabel(int uid) {
  return uid >= kHandUidBase ? "H" + std::to_string(uid - kHandUidBase + 1) : std::to_string(uid);
}

std::string lineKind(const EditableLine& line) {
  if (line.drawn()) return "drawn";
  return line.concave ? "concave" : "convex";
}

LinesFile toLinesFile(const LineSet& set, LineChoice choice, const std::vector<int>& selected,
                      const SimilarityTransform* robot) {
  LinesFile f;
  f.frame = robot ? "robot" : "sensor";
  int id = 0;
  for (const auto& l : set.lines()) {
    const bool chosen =
        choice == LineChoice::All || (choice == LineChoice::Kept && l.kept) ||
        (choice == LineChoice::Concave && l.concave) ||
        (choice == LineChoice::Selected && std::find(selected.begin(), selected.end(), l.uid) != selected.end());
    if (!chosen) continue;
    LineRecord r;
    r.p0 = robot ? robot->apply(l.p0) : l.p0;
    r.p1 = robot ? robot->apply(l.p1) : l.p1;
    r.has_extra = true;
    r.id = id++;
    r.normal0 = robot ? robot->applyToDirection(l.normals[0]) : l.normals[0];
    r.normal1 = robot ? robot->applyToDirection(l.normals[1]) : l.normals[1];
    r.concave = l.concave;
    r.name = l.name;
    f.lines.push_back(r);
  }
  return f;
}

}  // namespace seamline::edit
