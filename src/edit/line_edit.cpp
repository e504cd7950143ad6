#include "edit/line_edit.h"

#include <algorithm>

#include "core/errors.h"

namespace seamline::edit {

namespace {
std::size_t positionOf(const std::vector<EditableLine>& lines, int uid) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].uid == uid) return i;
  throw Error("the edit does not fit the lines: no line " + lineLabel(uid));
}
}  // namespace

void LineEdit::change(const EditableLine& before, const EditableLine& after) { changes_.push_back({before, after}); }

void LineEdit::remove(const LineSet& set, int uid) {
  const std::size_t at = positionOf(set.lines(), uid);
  removed_.emplace_back(at, set.lines()[at]);
  std::sort(removed_.begin(), removed_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

void LineEdit::add(const EditableLine& line) { added_.push_back(line); }

void LineEdit::apply(LineSet& set) const {
  // Checked first, so that a failed apply leaves the set as it was.
  for (const auto& c : changes_) positionOf(set.lines_, c.before.uid);
  for (const auto& r : removed_) positionOf(set.lines_, r.second.uid);
  for (const auto& c : changes_) set.lines_[positionOf(set.lines_, c.before.uid)] = c.after;
  // Back to front, so that the stored positions stay valid.
  for (auto it = removed_.rbegin(); it != removed_.rend(); ++it) {
    set.lines_.erase(set.lines_.begin() + static_cast<std::ptrdiff_t>(positionOf(set.lines_, it->second.uid)));
    if (it->second.source == LineSource::Detected) set.deleted_.push_back(it->second);
  }
  for (const auto& a : added_) set.lines_.push_back(a);
  set.next_hand_uid_ += static_cast<int>(added_.size());
}

void LineEdit::revert(LineSet& set) const {
  for (std::size_t k = 0; k < added_.size(); ++k) set.lines_.pop_back();
  set.next_hand_uid_ -= static_cast<int>(added_.size());
  for (auto it = removed_.rbegin(); it != removed_.rend(); ++it)
    if (it->second.source == LineSource::Detected) set.deleted_.pop_back();
  for (const auto& r : removed_) set.lines_.insert(set.lines_.begin() + static_cast<std::ptrdiff_t>(r.first), r.second);
  for (auto it = changes_.rbegin(); it != changes_.rend(); ++it)
    set.lines_[positionOf(set.lines_, it->after.uid)] = it->before;
}

std::vector<int> LineEdit::result() const {
  std::vector<int> uids;
  for (const auto& c : changes_) uids.push_back(c.after.uid);
  for (const auto& a : added_) uids.push_back(a.uid);
  return uids;
}

}  // namespace seamline::edit
