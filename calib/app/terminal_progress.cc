#include "calib/app/terminal_progress.h"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>

namespace roadcalib::app {

TerminalProgress::TerminalProgress()
    : start_(std::chrono::steady_clock::now()), interactive_(isatty(STDERR_FILENO) == 1) {}

ProgressCallback TerminalProgress::Callback() {
  return [this](const Progress& progress) { Show(progress); };
}

void TerminalProgress::Show(const Progress& progress) {
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const bool new_stage = progress.stage != last_stage_;
  if (new_stage) {
    Finish();
    last_stage_ = progress.stage;
    last_decile_ = 0;
  }
  const bool done = progress.total > 0 && progress.done >= progress.total;
  std::string line =
      progress.total > 0
          ? fmt::format("[{:7.1f} s] {}: {}/{}", elapsed_s, progress.stage, progress.done,
                        progress.total)
          : fmt::format("[{:7.1f} s] {}: {}", elapsed_s, progress.stage, progress.done);
  if (!progress.detail.empty()) line += ", " + progress.detail;
  if (interactive_) {
    fmt::print(stderr, "\r{}\x1b[K", line);
    line_open_ = true;
    if (done) Finish();
  } else {
    // Every tenth of the way, or every 50 steps when the total is unknown.
    const std::size_t decile = progress.total > 0 ? progress.done * 10 / progress.total
                                                  : progress.done / 50;
    if (new_stage || decile > last_decile_ || done) {
      fmt::print(stderr, "{}\n", line);
      last_decile_ = decile;
    }
  }
  std::fflush(stderr);
}

void TerminalProgress::Finish() {
  if (line_open_) fmt::print(stderr, "\n");
  line_open_ = false;
}

}  // namespace roadcalib::app
