// Progress of long work, reported by the libraries through a callback (they never print).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace roadcalib {

struct Progress {
  std::string stage;   // what is being done, e.g. "reading scans"
  std::size_t done = 0;
  std::size_t total = 0;  // 0 when unknown
  std::string detail;     // shown after the count (e.g. the current cost); not part of the stage
};

using ProgressCallback = std::function<void(const Progress&)>;

// Calls `callback` when it is set; libraries use this so that no callback means no reporting.
inline void ReportProgress(const ProgressCallback& callback, const std::string& stage,
                           std::size_t done, std::size_t total) {
  if (callback) callback(Progress{stage, done, total, {}});
}

}  // namespace roadcalib
