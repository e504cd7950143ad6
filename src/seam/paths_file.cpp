#include "seam/paths_file.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/text_rows.h"

namespace seamline::seam {

std::string formatPathsFile(const PathsFile& file) {
  std::ostringstream s;
  s << "# seamline paths v1\n# frame: " << file.frame << "\n# columns: id x y z tx ty tz nx ny nz\n";
  char buf[300];
  for (const OrientedPath& seam : file.seams) {
    for (const OrientedPoint& p : seam.points) {
      std::snprintf(buf, sizeof buf, "%d %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", seam.id, p.position.x(),
                    p.position.y(), p.position.z(), p.tangent.x(), p.tangent.y(), p.tangent.z(), p.normal.x(),
                    p.normal.y(), p.normal.z());
      s << buf;
    }
  }
  return s.str();
}

void writePathsFile(const PathsFile& file, const std::string& path) {
  const std::string text = formatPathsFile(file);
  writeFileAtomically(path, [&](std::ostream& o) { o << text; });
}

PathsFile parsePathsFile(const std::string& text, const std::string& name) {
  const TextRows rows = parseTextRows(text, name, TextFormat{"# seamline paths v1", "paths"});
  PathsFile out;
  out.frame = rows.frame;
  std::set<int> finished;  // ids whose rows have ended
  for (const TextRow& r : rows.rows) {
    const auto& v = r.values;
    const std::string where = "'" + name + "' line " + std::to_string(r.line);
    if (v.size() < 10)
      throw Error(where + ": a paths row needs 10 numbers (id x y z tx ty tz nx ny nz), got " +
                  std::to_string(v.size()));
    if (!(std::abs(v[0]) < 2e9) || v[0] != std::floor(v[0]))
      throw Error(where + ": the seam id must be a whole number, got " + std::to_string(v[0]));
    const int id = static_cast<int>(v[0]);
    if (out.seams.empty() || out.seams.back().id != id) {
      if (!out.seams.empty()) finished.insert(out.seams.back().id);
      // A seam's rows in two runs would make two seams with one id, or one seam
      // that jumps across the part: both are errors the writer must fix.
      if (finished.count(id))
        throw Error(where + ": the rows of seam " + std::to_string(id) +
                    " are not consecutive (another seam's rows come between them)");
      out.seams.push_back(OrientedPath{id, {}});
    }
    OrientedPoint p;
    p.position = {v[1], v[2], v[3]};
    p.tangent = {v[4], v[5], v[6]};
    p.normal = {v[7], v[8], v[9]};
    out.seams.back().points.push_back(p);
  }
  return out;
}

PathsFile readPathsFile(const std::string& path) { return parsePathsFile(readTextFile(path), path); }

}  // namespace seamline::seam
