// Cancel latency of the edge pipeline on 4 M points (docs/benchmarks.md, "Cancel"):
// the time from Progress::cancel() on another thread (as the workbench's Cancel and
// the CLI's Ctrl+C handler call it) to the pipeline's CancelledError, per long stage,
// with the cancel landing at 0, 1/4, 1/2 and 3/4 of the stage's own length. Beside
// it, the stage's length in the reference run (a full run in the same process), the
// ratio of the two, and the minor page faults of the cancelled run. With the path of
// seamline-cli as argument, also Ctrl+C (SIGINT) to the CLI's exit, per stage.
// Asserts nothing: the numbers are printed.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/cloud_io.h"
#include "core/config.h"
#include "core/errors.h"
#include "core/heap_setup.h"
#include "edges/edge_pipeline.h"
#include "sim/simulator.h"

namespace {

using Clock = std::chrono::steady_clock;
const char* const kStages[] = {"pass-through", "voxel grid", "planes", "inliers"};

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

long minorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

struct CancelSample {
  double latency_ms = -1;  // -1: the run ended before the cancel was sent
  long faults = 0;
  std::string landed;  // the stage the run was in when cancelled
};

// One run, cancelled `delay` after `stage` opens, from a second thread.
CancelSample cancelOnce(const seamline::PointCloud& cloud, const seamline::EdgeConfig& cfg, const std::string& stage,
                        Clock::duration delay) {
  std::mutex m;
  std::condition_variable cv;
  bool reached = false, ended = false;
  std::string current;
  seamline::Progress progress([&](double, const std::string& s) {
    std::lock_guard<std::mutex> lock(m);
    current = s;
    if (s == stage && !reached) {
      reached = true;
      cv.notify_all();
    }
  });
  Clock::time_point sent{}, caught{};
  std::string landed;
  std::thread canceller([&] {
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return reached || ended; });
    if (ended) return;
    cv.wait_for(lock, delay, [&] { return ended; });
    if (ended) return;
    landed = current;
    sent = Clock::now();
    progress.cancel();
  });
  CancelSample sample;
  const long f0 = minorFaults();
  try {
    seamline::edges::runEdgePipeline(cloud, cfg, &progress);
  } catch (const seamline::CancelledError&) {
    caught = Clock::now();
  }
  sample.faults = minorFaults() - f0;
  {
    std::lock_guard<std::mutex> lock(m);
    ended = true;
    cv.notify_all();
  }
  canceller.join();
  if (caught != Clock::time_point{} && sent != Clock::time_point{}) sample.latency_ms = ms(caught - sent);
  sample.landed = landed;
  return sample;
}

void engine(const seamline::PointCloud& cloud) {
  const seamline::EdgeConfig cfg;
  std::vector<double> full;
  std::map<std::string, std::vector<double>> stageMs;
  long fullFaults = 0;
  for (int i = 0; i < 3; ++i) {
    const long f0 = minorFaults();
    const auto t0 = Clock::now();
    const auto r = seamline::edges::runEdgePipeline(cloud, cfg);
    full.push_back(ms(Clock::now() - t0));
    fullFaults = minorFaults() - f0;
    for (const auto& [name, t] : r.timings_ms) stageMs[name].push_back(t);
  }
  std::printf("reference: full run median %.0f ms of 3 (%ld minor page faults)\n", medianOf(full), fullFaults);
  std::printf("engine: cancel() on a second thread to CancelledError, 4 delays into the stage x 3 runs:\n");
  std::printf("  %-13s %9s %11s %9s %8s %13s\n", "stage", "length", "median", "max", "max/len", "page faults");
  const std::map<std::string, std::string> timingKey = {
      {"pass-through", "passthrough"}, {"voxel grid", "voxel_grid"}, {"planes", "planes"}, {"inliers", "inliers"}};
  for (const std::string stage : kStages) {
    const auto key = timingKey.find(stage);
    const double length = stageMs.count(key->second) ? medianOf(stageMs[key->second]) : 0;
    std::vector<double> lat, faults;
    int missed = 0, elsewhere = 0;
    for (int rep = 0; rep < 3; ++rep)
      for (const double frac : {0.0, 0.25, 0.5, 0.75}) {
        const auto delay = std::chrono::microseconds(static_cast<long long>(frac * length * 1000));
        const CancelSample s = cancelOnce(cloud, cfg, stage, delay);
        if (s.latency_ms < 0) {
          ++missed;
          continue;
        }
        elsewhere += s.landed != stage;
        lat.push_back(s.latency_ms);
        faults.push_back(double(s.faults));
      }
    const double worst = lat.empty() ? 0 : *std::max_element(lat.begin(), lat.end());
    std::printf("  %-13s %6.0f ms %8.1f ms %6.1f ms %7.2fx %13.0f", stage.c_str(), length, medianOf(lat), worst,
                length > 0 ? worst / length : 0.0, medianOf(faults));
    if (missed || elsewhere) std::printf("  (%d ended first, %d landed in a later stage)", missed, elsewhere);
    std::printf("\n");
  }
}

// seamline-cli detect-edges on the cloud, SIGINT once `stage` shows on stderr; ms to exit.
double ctrlC(const std::string& cli, const std::string& cloud, const std::string& stage, const std::string& folder) {
  const std::string err = folder + "/cli.err";
  std::remove(err.c_str());  // else the last run's lines could be read before the child truncates them
  const pid_t pid = fork();
  if (pid == 0) {
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), n = open("/dev/null", O_RDWR);
    dup2(n, 0);
    dup2(n, 1);
    dup2(e, 2);
    setenv("SEAMLINE_PROGRESS_QUIET_MS", "0", 1);
    const std::string out = folder + "/lines.txt";
    execl(cli.c_str(), cli.c_str(), "detect-edges", cloud.c_str(), "-o", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::string needle = "% " + stage;
  for (;;) {
    std::ifstream in(err);
    std::stringstream s;
    s << in.rdbuf();
    if (s.str().find(needle) != std::string::npos) break;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return -1;  // over before the stage showed
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const auto sent = Clock::now();
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  const double t = ms(Clock::now() - sent);
  return WIFEXITED(status) && WEXITSTATUS(status) == 130 ? t : -1;
}

void cliRuns(const std::string& cli, const seamline::PointCloud& cloud) {
  char folder[] = "/tmp/seamline-bench-cancel-XXXXXX";
  if (!mkdtemp(folder)) return;
  const std::string path = std::string(folder) + "/big.pcd";
  seamline::saveCloudPcd(cloud, path);
  std::printf("seamline-cli detect-edges: SIGINT once the stage's progress line shows, to the exit (130), 5 runs:\n");
  for (const std::string stage : {"voxel grid", "planes", "inliers"}) {
    std::vector<double> t;
    int other = 0;
    for (int i = 0; i < 5; ++i) {
      const double v = ctrlC(cli, path, stage, folder);
      if (v < 0)
        ++other;
      else
        t.push_back(v);
    }
    const double worst = t.empty() ? 0 : *std::max_element(t.begin(), t.end());
    std::printf("  %-13s median %6.1f ms, max %6.1f ms", stage.c_str(), medianOf(t), worst);
    if (other) std::printf("  (%d runs ended before the signal or not with 130)", other);
    std::printf("\n");
  }
  std::remove(path.c_str());
  std::remove((std::string(folder) + "/cli.err").c_str());
  std::remove((std::string(folder) + "/lines.txt").c_str());
  rmdir(folder);
}

}  // namespace

int main(int argc, char** argv) {
  seamline::setUpHeap();  // as seamline-cli and the workbench do
  seamline::SimParams sp;
  sp.width = 2048;
  sp.height = 2048;
  sp.seed = 5;
  const auto sim = seamline::sim::simulate("tjoint", sp);
  std::printf("T joint 2048x2048 (%zu points, Kinect model), %u hardware threads\n", sim.cloud.size(),
              std::thread::hardware_concurrency());
  engine(sim.cloud);
  if (argc > 1) cliRuns(argv[1], sim.cloud);
  return 0;
}
