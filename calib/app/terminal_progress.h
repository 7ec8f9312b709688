// Shows library progress callbacks on the terminal: stage, count and elapsed time, rewritten in
// place on a terminal and printed every tenth of the way otherwise (logs, CI).
#pragma once

#include <chrono>
#include <string>

#include "render/common/progress.h"

namespace roadcalib::app {

class TerminalProgress {
 public:
  TerminalProgress();
  // A callback that reports into this object; it must not outlive it.
  ProgressCallback Callback();
  // Ends the current line, if any.
  void Finish();

 private:
  void Show(const Progress& progress);

  std::chrono::steady_clock::time_point start_;
  bool interactive_ = false;
  bool line_open_ = false;
  std::string last_stage_;
  std::size_t last_decile_ = 0;
};

}  // namespace roadcalib::app
