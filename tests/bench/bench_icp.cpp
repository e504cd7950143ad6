// Our point-to-plane ICP (src/registration) against PCL 1.13's on the same
// surface samples: the issue-25 cases (a view of the inside corner misplaced by
// 5 mm and 1 deg, and the two-sided T joint, whose overlap fixes only three
// directions), median time of several runs, minor page faults and allocations
// per run, and each one's error on the part. Asserts nothing (docs/benchmarks.md).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "alloc_count.h"
#include "core/heap_setup.h"
#include "registration/icp.h"
#include "registration/icp_case.h"
#include "registration/pcl_icp.h"

namespace {

using namespace seamline;

using testing::IcpCase;

double partErrorMm(const IcpCase& c, const Eigen::Isometry3d& correction) {
  return testing::partError(c, correction) * 1000;
}

void run(const IcpCase& c, int runs) {
  const registration::IcpOptions o;
  std::vector<double> oursMs, pclMs;
  bench::Cost oursCost, pclCost;
  registration::IcpResult ours;
  Eigen::Isometry3d pcl = Eigen::Isometry3d::Identity();
  for (int i = 0; i < runs; ++i) {
    oursCost = bench::measure([&] { ours = registration::alignPointToPlane(c.source, c.target, c.voxel, o); });
    pclCost = bench::measure([&] { pcl = testing::pclPointToPlane(c.source, c.target, c.voxel, o); });
    oursMs.push_back(oursCost.ms);
    pclMs.push_back(pclCost.ms);
  }
  std::sort(oursMs.begin(), oursMs.end());
  std::sort(pclMs.begin(), pclMs.end());
  const double om = oursMs[oursMs.size() / 2], pm = pclMs[pclMs.size() / 2];
  std::printf("%s: %zu source and %zu target samples (voxel %.1f mm), misplaced by up to %.2f mm on the part\n",
              c.name.c_str(), c.source.points.size(), c.target.points.size(), c.voxel * 1000,
              partErrorMm(c, Eigen::Isometry3d::Identity()));
  std::printf(
      "  ours: %8.1f ms (median of %d), %6ld page faults, %7lld allocations (%.1f MiB); error %.3f mm; "
      "%d directions fixed\n",
      om, runs, oursCost.faults, oursCost.allocations, oursCost.bytes / 1048576.0, partErrorMm(c, ours.correction),
      ours.constrained);
  std::printf("  PCL:  %8.1f ms (median of %d), %6ld page faults, %7lld allocations (%.1f MiB); error %.3f mm\n", pm,
              runs, pclCost.faults, pclCost.allocations, pclCost.bytes / 1048576.0, partErrorMm(c, pcl));
  std::printf("  PCL / ours: %.1fx\n", pm / om);
}

}  // namespace

int main(int argc, char** argv) {
  seamline::setUpHeap();
  const int runs = argc > 1 && std::strcmp(argv[1], "--quick") == 0 ? 1 : 5;
  run(testing::makeIcpCase("corner", -30, 30, {1, 1, -0.5}, {0.3, -0.5, 0.8}, {0, 0, 0.03}), runs);
  run(testing::makeIcpCase("tjoint", 45, 135, {0, 0, 1}, {1, 1, 0}, {0, 0, 0}), runs);
  return 0;
}
