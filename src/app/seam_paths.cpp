#include "app/seam_paths.h"

#include <algorithm>
#include <iterator>

#include "edges/edge_types.h"
#include "edit/line_set.h"

namespace seamline::app {

std::string pathLabel(const OrientedPath& path) {
  return isCurve(path) ? "C" + std::to_string(path.id - kCurvePathIdBase + 1) : "P" + std::to_string(path.id + 1);
}

std::string seamLabel(int key, const std::vector<OrientedPath>& paths) {
  if (key < kPathSeamKeyBase) return edit::lineLabel(key);
  const OrientedPath* p = findPath(paths, key - kPathSeamKeyBase);
  return p ? pathLabel(*p) : "path " + std::to_string(key - kPathSeamKeyBase);
}

std::string pathKind(const OrientedPath& path) { return isCurve(path) ? path.kind : "path"; }

std::vector<OrientedPath> curvePathsOf(const edges::EdgeResult& result) {
  std::vector<OrientedPath> out;
  for (const auto& c : result.curves) {
    OrientedPath p(kCurvePathIdBase + c.id, c.points);
    p.kind = c.kind;
    p.kept = c.concave;
    out.push_back(std::move(p));
  }
  return out;
}

bool sameCurves(const edges::EdgeResult& a, const edges::EdgeResult& b) {
  if (a.curves.size() != b.curves.size()) return false;
  for (std::size_t i = 0; i < a.curves.size(); ++i) {
    const auto &x = a.curves[i], &y = b.curves[i];
    if (x.kind != y.kind || x.points.size() != y.points.size() || x.center != y.center || x.radius != y.radius)
      return false;
  }
  return true;
}

std::vector<OrientedPath> withCurves(const std::vector<OrientedPath>& paths, std::vector<OrientedPath> curves) {
  std::vector<OrientedPath> out;
  for (const auto& p : paths)
    if (!isCurve(p)) out.push_back(p);
  for (auto& c : curves) out.push_back(std::move(c));
  return out;
}

std::vector<OrientedPath> withColourPaths(const std::vector<OrientedPath>& paths, std::vector<OrientedPath> colour) {
  std::vector<OrientedPath> out = std::move(colour);
  for (const auto& p : paths)
    if (isCurve(p)) out.push_back(p);
  return out;
}

std::vector<OrientedPath> keptPathsForExport(const std::vector<OrientedPath>& paths, const SimilarityTransform* robot) {
  std::vector<OrientedPath> out;
  for (const auto& p : paths) {
    if (!p.kept) continue;
    OrientedPath q(static_cast<int>(out.size()), p.points, p.name);
    q.kind = p.kind;
    if (robot)
      for (auto& s : q.points) {
        s.position = robot->apply(s.position);
        s.tangent = robot->applyToDirection(s.tangent);
        s.normal = robot->applyToDirection(s.normal);
      }
    out.push_back(std::move(q));
  }
  return out;
}

WeldSettings withoutPathWelds(const WeldSettings& weld, bool curves) {
  WeldSettings out = weld;
  for (auto it = out.seams.begin(); it != out.seams.end();) {
    const bool path = it->first >= kPathSeamKeyBase;
    const bool curve = it->first >= kPathSeamKeyBase + kCurvePathIdBase;
    it = path && curve == curves ? out.seams.erase(it) : std::next(it);
  }
  return out;
}

const OrientedPath* findPath(const std::vector<OrientedPath>& paths, int id) {
  const auto it = std::find_if(paths.begin(), paths.end(), [id](const OrientedPath& p) { return p.id == id; });
  return it == paths.end() ? nullptr : &*it;
}

}  // namespace seamline::app
