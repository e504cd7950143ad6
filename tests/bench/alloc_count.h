#pragma once
// What a benchmarked call costs besides its time: the minor page faults and the
// allocations (every operator new of the process is counted: alloc_count.cpp
// replaces them, so link it into one benchmark program only once).
#include <chrono>

namespace seamline::bench {

long long allocations();
long long allocatedBytes();
long minorFaults();

struct Cost {
  double ms = 0;
  long faults = 0;
  long long allocations = 0, bytes = 0;
};

template <class F> Cost measure(F&& f) {
  const long f0 = minorFaults();
  const long long a0 = allocations(), b0 = allocatedBytes();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  Cost c;
  c.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  c.faults = minorFaults() - f0;
  c.allocations = allocations() - a0;
  c.bytes = allocatedBytes() - b0;
  return c;
}

}  // namespace seamline::bench
