#include <iostream>

#include "cli/commands.h"

namespace seamline::cli {

Config loadConfigOption(const std::string& path) {
  Config c;
  if (path.empty()) return c;
  std::vector<std::string> warnings;
  c = loadConfigFile(path, c, &warnings);
  for (const auto& w : warnings) std::cerr << "seamline-cli: warning: " << w << "\n";
  return c;
}

}  // namespace seamline::cli
