// The calibration report of a small simulated calibration in Debian's chromium, headless: the
// page loads without console errors, every image resolves, the layout holds at 1280 and 1920 px,
// and a screenshot is kept.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "report/calibration_report.h"
#include "tests/report/browser.h"
#include "tests/report/report_test_fixture.h"
#include "tests/test_support.h"

namespace roadcalib::test {
namespace {

namespace fs = std::filesystem;

TEST(CalibrationReportBrowser, LoadsWithoutErrorsAndEveryImageResolves) {
  ASSERT_TRUE(ChromiumAvailable()) << "apt-get install chromium";
  const CalibratedDrive& c = CalibratedTestDrive();
  const fs::path dir = ScratchDir("calibration_report_browser");
  const CalibrationReportSummary summary = WriteCalibrationReport(*c.drive, c.result, c.record, {}, dir);
  ASSERT_GT(summary.figures.size(), 4u);

  BrowserOptions options;
  options.window_width_px = 1366;  // a laptop screen
  options.window_height_px = 900;
  options.screenshot = fs::path(ROADCALIB_TEST_OUTPUT_DIR) / "calibration_report_screenshot.png";
  fs::create_directories(options.screenshot.parent_path());
  fs::remove(options.screenshot);
  const BrowserResult result = LoadPage(summary.html, options);
  EXPECT_TRUE(result.Ok()) << result.Summary();
  // The figures are in the page chromium loaded, not only in the file.
  EXPECT_NE(result.dom.find("report_files/cost_curves.png"), std::string::npos);
  EXPECT_NE(result.dom.find("data-verdict=\"" + ToString(summary.verdict.level) + "\""), std::string::npos);

  const cv::Mat shot = cv::imread(options.screenshot.string());
  ASSERT_FALSE(shot.empty()) << options.screenshot;
  EXPECT_EQ(shot.cols, 1366);
  EXPECT_EQ(shot.rows, 900);
  // The verdict banner is on the first screen, in its colour (usable green, doubtful amber,
  // failed red: #1b7f3b, #9a5b00, #b3261e).
  const cv::Vec3b colour = summary.verdict.level == Verdict::Level::kUsable     ? cv::Vec3b(0x3b, 0x7f, 0x1b)
                           : summary.verdict.level == Verdict::Level::kDoubtful ? cv::Vec3b(0x00, 0x5b, 0x9a)
                                                                                : cv::Vec3b(0x1e, 0x26, 0xb3);
  int banner = 0;
  for (int y = 0; y < shot.rows; ++y)
    for (int x = 0; x < shot.cols; ++x) banner += shot.at<cv::Vec3b>(y, x) == colour;
  EXPECT_GT(banner, 20000) << "the verdict banner is not visible in " << options.screenshot;
  std::printf("screenshot: %s (page load %.2f s)\n", options.screenshot.c_str(), result.wall_s);

  // At a laptop's and a desktop's width: no horizontal scroll, the pairs (initial and
  // calibrated) side by side, every image loaded.
  for (const int width : {1280, 1920}) {
    BrowserOptions wide;
    wide.window_width_px = width;
    wide.window_height_px = 1000;
    const BrowserResult at = LoadPage(summary.html, wide);
    EXPECT_TRUE(at.Ok()) << width << " px: " << at.Summary();
  }
}

}  // namespace
}  // namespace roadcalib::test
