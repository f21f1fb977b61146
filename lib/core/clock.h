// Wall-clock timing of runs and their parts (timings are reported, never compared).
#pragma once

#include <chrono>

namespace pgb {

using Clock = std::chrono::steady_clock;

/// Seconds since t0.
inline double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace pgb
