#include "cli/args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace seamline::cli {

Args parseArgs(const std::vector<std::string>& argv, const std::set<std::string>& with_value,
               const std::set<std::string>& flags) {
  Args a;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& s = argv[i];
    if (s.size() > 1 && s[0] == '-' && !(s.size() > 1 && (std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.'))) {
      if (with_value.count(s)) {
        if (i + 1 >= argv.size()) throw UsageError("option " + s + " needs a value");
        a.values[s] = argv[++i];
      } else if (flags.count(s)) {
        a.flags.insert(s);
      } else {
        throw UsageError("unknown option " + s);
      }
    } else {
      a.positional.push_back(s);
    }
  }
  return a;
}

double parseNumber(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v))
    throw UsageError(option + " needs a number, got '" + text + "'");
  return v;
}

long long parseInteger(const std::string& option, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0) throw UsageError(option + " needs a whole number, got '" + text + "'");
  return v;
}

}  // namespace seamline::cli
