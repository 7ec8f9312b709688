// Test helper: loads a local HTML page in Debian's chromium, headless (/usr/bin/chromium), saves a
// screenshot and reports what went wrong on the page: console errors and images that did not
// resolve.
//
// How (measured with Chromium 156, new headless mode): chromium's own logging
// (--enable-logging=stderr --v=0) prints console messages as "INFO:CONSOLE..." lines with no
// level, and prints nothing for an image that failed to load. So the page is instrumented
// instead: a copy of it, written to a fresh temporary folder with <base href> pointing back at the
// page's own folder (relative links resolve as in the original), gets a script at the top of its
// <head>. The script records console.error calls, uncaught errors, failed <script>/<link> loads
// and unhandled rejections, forces lazy images to load, and after the load event, once every
// image has loaded or failed (decode at most 2 s) and settle_ms more have passed, writes one line
// per problem, URI-encoded, into a <script type="text/plain"> in <head> (not rendered, so the
// screenshot is unchanged): "BROKEN_IMAGE src" for each <img> with !complete or naturalWidth == 0,
// "CONSOLE_ERROR text", "LAYOUT text" (a horizontal scroll; pairs of a .grid2 not on one row),
// then "DONE". One chromium run with --dump-dom --screenshot
// --virtual-time-budget (timers run in virtual time, so the dump waits for the report and the
// settling costs no wall time) yields both the DOM, parsed for those lines, and the screenshot. A
// page whose report is missing is not `finished` and fails Ok(). Not covered: CSS background
// images, images in iframes, fetch() errors, errors later than settle_ms after load.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace roadcalib::test {

struct BrowserOptions {
  std::filesystem::path chromium = "/usr/bin/chromium";
  int window_width_px = 1280;
  int window_height_px = 900;
  std::filesystem::path screenshot;    // PNG to write; empty: none
  int settle_ms = 500;                 // after load, console errors are collected this long
  int virtual_time_budget_ms = 10000;  // virtual time: costs wall time only if the page is busy
  double timeout_s = 60.0;             // chromium is killed after this (wall clock)
};

struct BrowserResult {
  bool finished = false;                    // chromium exited and the page's script reported
  int exit_status = 0;                      // chromium's; -1 when it was killed for the timeout
  std::vector<std::string> console_errors;  // console.error, uncaught errors, rejections
  std::vector<std::string> broken_images;   // src of each <img> with no decoded pixels
  // The page wider than the window (a horizontal scroll), or a pair of a .grid2's children not
  // side by side on one row.
  std::vector<std::string> layout_problems;
  std::vector<std::string> console_log;     // every console line chromium printed (diagnostic)
  std::string dom;                          // the serialised DOM after load
  std::string chromium_stderr;              // for diagnostics when finished is false
  double wall_s = 0.0;

  bool Ok() const {
    return finished && console_errors.empty() && broken_images.empty() && layout_problems.empty();
  }
  std::string Summary() const;  // one readable paragraph for a test's failure message
};

bool ChromiumAvailable(const BrowserOptions& options = {});

// Loads `page` (a local .html file) and reports. Throws std::runtime_error if chromium cannot be
// started or the page cannot be read.
BrowserResult LoadPage(const std::filesystem::path& page, const BrowserOptions& options = {});

}  // namespace roadcalib::test
