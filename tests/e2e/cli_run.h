#pragma once
// Runs seamline-cli as a process for the end-to-end tests.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace seamline::e2e {

struct CliRun {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// ctest runs test cases as parallel processes: each gets a new, empty folder of
// its own (mkdtemp: a folder named by the process id could be one a test of an
// earlier run left behind under a reused id).
inline std::string dir(const std::string& prefix) {
  static const std::string d = [&] {
    std::string path = ::testing::TempDir() + "/" + prefix + "XXXXXX";
    if (mkdtemp(path.data()) == nullptr) ADD_FAILURE() << "cannot make a folder like " << path;
    return path;
  }();
  return d;
}

inline CliRun runCli(const std::string& folder, const std::string& args) {
  const std::string o = folder + "/cli.out", e = folder + "/cli.err";
  const std::string cmd = std::string(SEAMLINE_CLI) + " " + args + " >" + o + " 2>" + e + " </dev/null";
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

}  // namespace seamline::e2e
