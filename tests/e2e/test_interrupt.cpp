// Interrupted runs (docs/cli.md, "Progress and Ctrl+C"): a writer killed by
// SIGKILL midway leaves the old output intact and the next run of that output
// removes the temporary file it left; Ctrl+C cancels long work through the
// engine's Progress with exit 130 and every output untouched; progress goes to
// stderr as lines when stderr is no terminal, as a bar on a terminal, and the
// summary on stdout stays one line.
#include <gtest/gtest.h>

#include <dirent.h>
#include <fcntl.h>
#include <pty.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <utime.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "e2e/cli_run.h"

namespace {

using Clock = std::chrono::steady_clock;
using seamline::e2e::slurp;
using seamline::e2e::write;

std::string dir() { return seamline::e2e::dir("seamline-interrupt-"); }

// seamline-cli with stdout and stderr into files; returns the child's pid.
pid_t spawn(const std::vector<std::string>& args, const std::string& out, const std::string& err) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = open("/dev/null", O_RDONLY);
    dup2(o, 1);
    dup2(e, 2);
    dup2(in, 0);
    // Every stage's progress from the start: on a fast machine the half second
    // of quiet would swallow the stages these tests wait for.
    setenv("SEAMLINE_PROGRESS_QUIET_MS", "0", 1);
    std::vector<char*> argv;
    static const std::string cli = SEAMLINE_CLI;
    argv.push_back(const_cast<char*>(cli.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(cli.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::vector<std::string> entries(const std::string& folder) {
  std::vector<std::string> names;
  if (DIR* d = opendir(folder.c_str())) {
    while (const dirent* e = readdir(d))
      if (e->d_name[0] != '.') names.push_back(e->d_name);
    closedir(d);
  }
  return names;
}

std::vector<std::string> temporaries(const std::string& folder) {
  std::vector<std::string> found;
  for (const auto& n : entries(folder))
    if (n.find(".tmp-") != std::string::npos || n.find(".old-") != std::string::npos) found.push_back(n);
  return found;
}

long long mtimeNs(const std::string& path) {
  struct stat st {};
  stat(path.c_str(), &st);
  return static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
}

void oldFile(const std::string& path) {
  write(path, "precious\n");
  const struct utimbuf old { 1000000000, 1000000000 };
  utime(path.c_str(), &old);
}

// A cloud of 2048x2048 pixels (4 M points) whose detection takes seconds. Shared
// by the test processes; the CLI writes it atomically, so two making it at once
// is harmless.
std::string bigCloud() {
  const std::string path = ::testing::TempDir() + "/seamline-interrupt-big-" + std::to_string(getuid()) + ".pcd";
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) {
    const seamline::e2e::CliRun g =
        seamline::e2e::runCli(dir(), "generate tjoint --resolution 2048x2048 --seed 5 -o " + path);
    EXPECT_EQ(g.code, 0) << g.err;
  }
  return path;
}

TEST(Interrupt, AWriterKilledMidwayLeavesTheOldFileAndTheNextRunCleansUp) {
  const std::string folder = dir() + "/kill";
  mkdir(folder.c_str(), 0755);
  const std::string out = folder + "/big.pcd";
  oldFile(out);
  const long long mtime = mtimeNs(out);
  // 3000x3000 pixels: a 144 MB cloud, written for long enough to be caught.
  const pid_t pid =
      spawn({"generate", "tjoint", "--resolution", "3000x3000", "-o", out}, dir() + "/k.out", dir() + "/k.err");
  bool caught = false;
  const auto give_up = Clock::now() + std::chrono::minutes(5);
  while (!caught && Clock::now() < give_up) {
    for (const auto& t : temporaries(folder)) {
      struct stat st {};
      if (t.rfind("big.pcd.tmp-", 0) == 0 && stat((folder + "/" + t).c_str(), &st) == 0 && st.st_size > 0)
        caught = true;
    }
    if (!caught) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  EXPECT_EQ(waitExit(pid), 128 + SIGKILL);
  ASSERT_TRUE(caught) << "the writer was never seen writing";
  EXPECT_EQ(slurp(out), "precious\n");
  EXPECT_EQ(mtimeNs(out), mtime);
  EXPECT_EQ(temporaries(folder).size(), 1u) << "SIGKILL leaves the temporary file; nothing can remove it then";

  // The next run of the same output removes it (its lock died with the writer).
  const seamline::e2e::CliRun r = seamline::e2e::runCli(dir(), "generate tjoint -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(temporaries(folder).empty()) << temporaries(folder).front();
  EXPECT_NE(slurp(out).substr(0, 20), "precious\n");
}

TEST(Interrupt, CtrlCCancelsWithExit130AndLeavesEveryOutput) {
  const std::string cloud = bigCloud();
  const std::string folder = dir() + "/sigint";
  mkdir(folder.c_str(), 0755);
  const std::string lines = folder + "/lines.txt", json = folder + "/report.json";
  oldFile(lines);
  oldFile(json);
  const long long m1 = mtimeNs(lines), m2 = mtimeNs(json);
  const std::string err = dir() + "/i.err";
  const pid_t pid = spawn({"detect-edges", cloud, "-o", lines, "--json", json}, dir() + "/i.out", err);
  // Once the pipeline reports from its voxel grid or a later stage (a progress
  // line on stderr), Ctrl+C: the voxel grid, planes and inliers of 4 M points
  // are a few hundred milliseconds of work still to come.
  bool running = false;
  const auto give_up = Clock::now() + std::chrono::minutes(5);
  while (!running && Clock::now() < give_up) {
    const std::string e = slurp(err);
    running = e.find("% voxel grid") != std::string::npos || e.find("% planes") != std::string::npos ||
              e.find("% inliers") != std::string::npos;
    if (!running) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(running) << slurp(err);
  const auto sent = Clock::now();
  kill(pid, SIGINT);
  const int code = waitExit(pid);
  const double seconds = std::chrono::duration<double>(Clock::now() - sent).count();
  EXPECT_EQ(code, 130) << slurp(err);
  EXPECT_NE(slurp(err).find("cancelled; no output was changed"), std::string::npos) << slurp(err);
  EXPECT_TRUE(slurp(dir() + "/i.out").empty()) << "no summary line for a cancelled run";
  std::printf("[ measure  ] Ctrl+C to exit: %.3f s\n", seconds);
  // A hang bound, not a timing: bench_cancel measures the latency (docs/benchmarks.md,
  // "Cancel latency": at most 0.29 s from SIGINT to exit on 4 M points under load).
  EXPECT_LT(seconds, 3.0) << "the pipeline stops at its next report";
  EXPECT_EQ(slurp(lines), "precious\n");
  EXPECT_EQ(slurp(json), "precious\n");
  EXPECT_EQ(mtimeNs(lines), m1);
  EXPECT_EQ(mtimeNs(json), m2);
  EXPECT_TRUE(temporaries(folder).empty());
}

TEST(Interrupt, ProgressGoesToStderrAndTheSummaryStaysOneLine) {
  const std::string cloud = bigCloud();
  const std::string lines = dir() + "/p-lines.txt";
  const pid_t pid = spawn({"detect-edges", cloud, "-o", lines}, dir() + "/p.out", dir() + "/p.err");
  ASSERT_EQ(waitExit(pid), 0) << slurp(dir() + "/p.err");
  const std::string out = slurp(dir() + "/p.out"), err = slurp(dir() + "/p.err");
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_EQ(out.rfind("seamline-cli: ", 0), 0u) << out;
  EXPECT_NE(out.find(" lines ("), std::string::npos) << out;
  // Not a terminal: plain lines, no carriage returns or escape sequences.
  const std::size_t planes = err.find("% planes\n");
  ASSERT_NE(planes, std::string::npos) << err;
  EXPECT_EQ(err.rfind("seamline-cli: ", planes), err.rfind('\n', planes) + 1) << "a line of its own: " << err;
  EXPECT_EQ(err.find('\r'), std::string::npos);
  EXPECT_EQ(err.find('\033'), std::string::npos);
}

TEST(Interrupt, OnATerminalProgressIsABarRedrawnInPlace) {
  const std::string cloud = bigCloud();
  const std::string lines = dir() + "/t-lines.txt";
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setenv("SEAMLINE_PROGRESS_QUIET_MS", "0", 1);
    execl(SEAMLINE_CLI, SEAMLINE_CLI, "detect-edges", cloud.c_str(), "-o", lines.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::string screen;
  char buf[4096];
  for (ssize_t n; (n = read(master, buf, sizeof buf)) > 0;) screen.append(buf, static_cast<std::size_t>(n));
  close(master);
  ASSERT_EQ(waitExit(pid), 0) << screen;
  EXPECT_NE(screen.find("\r\033[K["), std::string::npos) << "a bar redrawn in place";
  EXPECT_NE(screen.find("#"), std::string::npos);
  EXPECT_NE(screen.find("% planes"), std::string::npos);
  EXPECT_NE(screen.find("seamline-cli: "), std::string::npos) << "the summary";
}

}  // namespace
