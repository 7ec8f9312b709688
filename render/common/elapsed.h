// Wall-clock time of a piece of work, for the timings a result reports.
#pragma once

#include <chrono>

namespace roadcalib {

using SteadyClock = std::chrono::steady_clock;

// Seconds from `since` to now.
inline double SecondsSince(SteadyClock::time_point since) {
  return std::chrono::duration<double>(SteadyClock::now() - since).count();
}

}  // namespace roadcalib
