#include "core/text_rows.h"

#include <cstdlib>
#include <sstream>

#include "core/errors.h"

namespace seamline {

namespace {
std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}
}  // namespace

std::string TextRows::comment(const std::string& key) const {
  for (const std::string& c : comments)
    if (c.rfind(key, 0) == 0) return trimmed(c.substr(key.size()));
  return {};
}

TextRows parseTextRows(const std::string& text, const std::string& name, const TextFormat& format) {
  std::istringstream in(text);
  std::string line;
  TextRows out;
  bool sawVersion = false;
  std::size_t lineNo = 0;
  std::vector<std::string> pending;  // comments before the next row
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!sawVersion) {
      // "# seamline path v1" is a prefix of neither "# seamline paths v1" nor the
      // reverse, but "v1" is of "v10": insist on the end of the word.
      const std::string& v = format.version;
      const bool match =
          line.rfind(v, 0) == 0 && (line.size() == v.size() || line[v.size()] == ' ' || line[v.size()] == '\t');
      if (!match)
        throw Error("'" + name + "' is not a seamline " + format.kind + " v1 file (first line must be '" + v + "')");
      sawVersion = true;
      continue;
    }
    if (line[0] == '#') {
      const std::string key = "# frame:";
      if (line.rfind(key, 0) == 0) {
        std::istringstream fs(line.substr(key.size()));
        fs >> out.frame;
      }
      out.comments.push_back(line);
      pending.push_back(line);
      continue;
    }
    std::istringstream ls(line.substr(0, line.find('#')));
    TextRow row;
    row.line = lineNo;
    for (std::string tok; ls >> tok;) {
      if (row.tokens.size() < format.numeric) {
        char* end = nullptr;
        const double d = std::strtod(tok.c_str(), &end);
        if (end == tok.c_str() || *end != '\0') throw Error(row.where(name) + ": '" + tok + "' is not a number");
        row.values.push_back(d);
      }
      row.tokens.push_back(tok);
    }
    if (row.tokens.empty()) continue;  // an indented comment: only blanks before the '#'
    row.comments = std::move(pending);
    pending.clear();
    out.rows.push_back(std::move(row));
  }
  if (!sawVersion) throw Error("'" + name + "' is empty, not a seamline " + format.kind + " file");
  return out;
}

}  // namespace seamline
