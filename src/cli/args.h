#pragma once
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace seamline::cli {

// A mistake in the command line itself: the CLI prints it with the usage and exits 2.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& m) : std::runtime_error(m) {}
};

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // --key VALUE
  std::set<std::string> flags;                 // --flag

  bool has(const std::string& key) const { return values.count(key) || flags.count(key); }
  std::string value(const std::string& key, const std::string& fallback = "") const {
    const auto it = values.find(key);
    return it == values.end() ? fallback : it->second;
  }
};

// Options not in `with_value` or `flags` are usage errors.
Args parseArgs(const std::vector<std::string>& argv, const std::set<std::string>& with_value,
               const std::set<std::string>& flags);

double parseNumber(const std::string& option, const std::string& text);
long long parseInteger(const std::string& option, const std::string& text);

}  // namespace seamline::cli
