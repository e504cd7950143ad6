#pragma once
// The document's path seams: the colour-seam paths (one per marker blob) and
// the curved edge seams (pipe to plate) beside the lines. Both are
// OrientedPaths in Session::paths(); a curve carries its kind ("circle",
// "ellipse") and an id from kCurvePathIdBase on, so the two never share an id.
#include <string>
#include <vector>

#include "app/weld_settings.h"
#include "core/oriented_path.h"
#include "core/types.h"

namespace seamline::edges {
struct EdgeResult;
}

namespace seamline::app {

// Curve ids start here (curve n of the detection is kCurvePathIdBase + n);
// colour paths are numbered from 0 by blob size.
constexpr int kCurvePathIdBase = 1000;
// The key of a path's own weld settings in WeldSettings::seams, apart from the
// line uids (detected ones from 0, hand lines from 1000000).
constexpr int kPathSeamKeyBase = 2000000;
inline int pathSeamKey(int path_id) { return kPathSeamKeyBase + path_id; }

inline bool isCurve(const OrientedPath& path) { return !path.kind.empty(); }
// What the operator reads: "P1" for the first colour path, "C1" for the first curve.
std::string pathLabel(const OrientedPath& path);
// A seam's label by its weld-settings key: a line's ("12", "H3") or a path's ("C1").
std::string seamLabel(int key, const std::vector<OrientedPath>& paths);
// The lines table's kind: "circle" or "ellipse" for a curve, "path" for a colour path.
std::string pathKind(const OrientedPath& path);

// The detection's curved seams as paths: ids from kCurvePathIdBase, their kind,
// kept when concave (a fillet: the pipe on the plate's free side), as a new
// concave line is.
std::vector<OrientedPath> curvePathsOf(const edges::EdgeResult& result);
// The curves of two detections are the same seams (a re-run that changed only
// the lines): the operator's edits of the curve paths then stay.
bool sameCurves(const edges::EdgeResult& a, const edges::EdgeResult& b);
// `paths` with its curves replaced by `curves` (the colour paths stay, first).
std::vector<OrientedPath> withCurves(const std::vector<OrientedPath>& paths, std::vector<OrientedPath> curves);
// The colour paths of `paths` replaced by `colour` (the curves stay, after them).
std::vector<OrientedPath> withColourPaths(const std::vector<OrientedPath>& paths, std::vector<OrientedPath> colour);

// The kept paths in the document's order, mapped by `robot` when given, numbered
// 0, 1, ... as File > Export paths writes them (what detect-edges --curves numbers
// the curves when all are kept).
std::vector<OrientedPath> keptPathsForExport(const std::vector<OrientedPath>& paths, const SimilarityTransform* robot);

const OrientedPath* findPath(const std::vector<OrientedPath>& paths, int id);

// `weld` without the own settings of the curves (`curves`) or of the colour
// paths: new paths of that kind reuse the ids, so old settings must not pass to
// them.
WeldSettings withoutPathWelds(const WeldSettings& weld, bool curves);

}  // namespace seamline::app
