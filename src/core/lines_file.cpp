#include "core/lines_file.h"

#include <cstdio>
#include <sstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/number_cast.h"
#include "core/text_rows.h"

namespace seamline {

namespace {
const std::string kVersion = "# seamline lines v1";
const char* kColumns = "# columns: x0 y0 z0 x1 y1 z1 id n0x n0y n0z n1x n1y n1z concave length";
const std::string kNameKey = "# name:";

// A name on one comment line: line breaks become spaces.
std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}
}  // namespace

std::string formatLinesFile(const LinesFile& file) {
  std::ostringstream out;
  out << kVersion << "\n# frame: " << file.frame << "\n" << kColumns << "\n";
  char buf[512];
  for (const auto& l : file.lines) {
    if (!l.comment.empty()) out << "# " << oneLine(l.comment) << "\n";
    if (!l.name.empty()) out << kNameKey << " " << oneLine(l.name) << "\n";
    std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f %.6f %.6f %.6f %d %.6f %.6f %.6f %.6f %.6f %.6f %d %.6f\n", l.p0.x(),
                  l.p0.y(), l.p0.z(), l.p1.x(), l.p1.y(), l.p1.z(), l.id, l.normal0.x(), l.normal0.y(), l.normal0.z(),
                  l.normal1.x(), l.normal1.y(), l.normal1.z(), l.concave ? 1 : 0, l.length());
    out << buf;
  }
  return out.str();
}

void writeLinesFile(const LinesFile& file, const std::string& path) {
  const std::string text = formatLinesFile(file);
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

LinesFile parseLinesFile(const std::string& text, const std::string& name) {
  const TextRows rows = parseTextRows(text, name, TextFormat{kVersion, "lines"});
  LinesFile file;
  file.frame = rows.frame;
  for (const TextRow& row : rows.rows) {
    const std::vector<double>& v = row.values;
    if (v.size() < 6)
      throw Error(row.where(name) + ": a line needs 6 numbers (x0 y0 z0 x1 y1 z1), got " + std::to_string(v.size()));
    LineRecord r;
    r.p0 = {v[0], v[1], v[2]};
    r.p1 = {v[3], v[4], v[5]};
    if (v.size() >= 14) {
      r.has_extra = true;
      const std::optional<int> id = wholeOf<int>(v[6]);
      if (!id)
        throw Error(row.where(name) + ": the id '" + row.tokens[6] +
                    "' is not a whole number within the range of an int");
      r.id = *id;
      r.normal0 = {v[7], v[8], v[9]};
      r.normal1 = {v[10], v[11], v[12]};
      r.concave = v[13] != 0.0;
    }
    // A "# name:" line just before the row names it.
    for (const std::string& c : row.comments)
      if (c.rfind(kNameKey, 0) == 0) {
        const auto b = c.find_first_not_of(" \t", kNameKey.size());
        r.name = b == std::string::npos ? std::string() : c.substr(b);
      }
    file.lines.push_back(r);
  }
  return file;
}

LinesFile readLinesFile(const std::string& path) { return parseLinesFile(readTextFile(path), path); }

}  // namespace seamline
