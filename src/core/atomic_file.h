#pragma once
#include <functional>
#include <ostream>
#include <string>

namespace seamline {

// Writes `path` through a temporary file in the same folder and renames it over
// the target only when `write` returned and the stream is good, so a failed run
// never leaves a half-written file or destroys an existing one. A symbolic link
// stays a link (its target is replaced). One output of several: see OutputSet.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary = false);

// Reads a whole text file; throws Error with the path when it cannot.
std::string readTextFile(const std::string& path);

}  // namespace seamline
