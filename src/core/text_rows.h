#pragma once
// The rows of a seamline text file (lines v1, path v1, paths v1, poses v1): the
// version line first, '#' comments, an optional "# frame:" line, then rows of
// whitespace-separated fields. One reader for all of them, so that each reports
// the file and the line of a bad row in the same words.
#include <cstddef>
#include <string>
#include <vector>

namespace seamline {

struct TextRow {
  std::size_t line = 0;               // 1-based line number in the file, for messages
  std::vector<std::string> tokens;    // the fields as written
  std::vector<double> values;         // the numeric fields (TextFormat::numeric), parsed
  std::vector<std::string> comments;  // the comment lines since the previous row, as written
  // "'NAME' line N", the start of a message about this row.
  std::string where(const std::string& name) const { return "'" + name + "' line " + std::to_string(line); }
};

struct TextRows {
  std::string frame = "sensor";
  std::vector<std::string> comments;  // every comment line after the version line, in order
  std::vector<TextRow> rows;
  // The text after `key` ("# source:") of the first comment that starts with it,
  // trimmed; empty when there is none.
  std::string comment(const std::string& key) const;
};

struct TextFormat {
  std::string version;  // "# seamline path v1"
  std::string kind;     // "path", for messages
  // How many leading fields must be numbers (the rest are words, as a pose's
  // kind); all of them by default.
  std::size_t numeric = static_cast<std::size_t>(-1);
};

// Throws Error when the first non-blank line is not the version (a longer word
// such as "v10" is not "v1") or a numeric field is not a number.
TextRows parseTextRows(const std::string& text, const std::string& name, const TextFormat& format);

}  // namespace seamline
