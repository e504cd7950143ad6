#include "core/lines_file.h"

#include <cstdio>
#include <sstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/number_cast.h"

namespace seamline {

namespace {
const char* kVersion = "# seamline lines v1";
const char* kColumns =
    "# columns: x0 y0 z0 x1 y1 z1 id n0x n0y n0z n1x n1y n1z concave length";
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
    if (!l.name.empty()) out << kNameKey << " " << oneLine(l.name) << "\n";
    std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f %.6f %.6f %.6f %d %.6f %.6f %.6f %.6f %.6f %.6f %d %.6f\n",
                  l.p0.x(), l.p0.y(), l.p0.z(), l.p1.x(), l.p1.y(), l.p1.z(), l.id, l.normal0.x(),
                  l.normal0.y(), l.normal0.z(), l.normal1.x(), l.normal1.y(), l.normal1.z(),
                  l.concave ? 1 : 0, l.length());
    out << buf;
  }
  return out.str();
}

void writeLinesFile(const LinesFile& file, const std::string& path) {
  const std::string text = formatLinesFile(file);
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

LinesFile parseLinesFile(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  LinesFile file;
  bool sawVersion = false;
  std::size_t lineNo = 0;
  std::string pendingName;  // a "# name:" line names the row after it
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!sawVersion) {
      // "v1" is a prefix of "v10": the version must end the word.
      const std::string version = kVersion;
      const bool match = line.rfind(version, 0) == 0 && (line.size() == version.size() ||
                                                         line[version.size()] == ' ' || line[version.size()] == '\t');
      if (!match)
        throw Error("'" + name + "' is not a seamline lines v1 file (first line must be '" + kVersion + "')");
      sawVersion = true;
      continue;
    }
    if (line[0] == '#') {
      const std::string key = "# frame:";
      if (line.rfind(key, 0) == 0) {
        std::istringstream fs(line.substr(key.size()));
        fs >> file.frame;
      } else if (line.rfind(kNameKey, 0) == 0) {
        const auto b = line.find_first_not_of(" \t", kNameKey.size());
        pendingName = b == std::string::npos ? std::string() : line.substr(b);
      }
      continue;
    }
    std::istringstream ls(line.substr(0, line.find('#')));
    std::vector<double> v;
    std::vector<std::string> tokens;  // as written, for the messages
    std::string tok;
    while (ls >> tok) {
      tokens.push_back(tok);
      char* end = nullptr;
      const double d = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0')
        throw Error("'" + name + "' line " + std::to_string(lineNo) + ": '" + tok + "' is not a number");
      v.push_back(d);
    }
    if (v.size() < 6)
      throw Error("'" + name + "' line " + std::to_string(lineNo) + ": a line needs 6 numbers (x0 y0 z0 x1 y1 z1), got " +
                  std::to_string(v.size()));
    LineRecord r;
    r.p0 = {v[0], v[1], v[2]};
    r.p1 = {v[3], v[4], v[5]};
    if (v.size() >= 14) {
      r.has_extra = true;
      const std::optional<int> id = wholeOf<int>(v[6]);
      if (!id)
        throw Error("'" + name + "' line " + std::to_string(lineNo) + ": the id '" + tokens[6] +
                    "' is not a whole number within the range of an int");
      r.id = *id;
      r.normal0 = {v[7], v[8], v[9]};
      r.normal1 = {v[10], v[11], v[12]};
      r.concave = v[13] != 0.0;
    }
    r.name = std::move(pendingName);
    pendingName.clear();
    file.lines.push_back(r);
  }
  if (!sawVersion) throw Error("'" + name + "' is empty, not a seamline lines file");
  return file;
}

LinesFile readLinesFile(const std::string& path) { return parseLinesFile(readTextFile(path), path); }

}  // namespace seamline
