#include "tests/report/browser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/test_support.h"

namespace roadcalib::test {
namespace {

namespace fs = std::filesystem;

void WriteText(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

// A page folder with a real image in a subfolder (relative links, as the report uses).
fs::path PageFolder(const std::string& name) {
  const fs::path dir = ScratchDir(name);
  fs::create_directories(dir / "images");
  cv::Mat image(40, 60, CV_8UC3, cv::Scalar(30, 160, 220));
  cv::imwrite((dir / "images" / "good.png").string(), image);
  return dir;
}

bool Contains(const std::vector<std::string>& items, const std::string& part) {
  return std::any_of(items.begin(), items.end(),
                     [&](const std::string& s) { return s.find(part) != std::string::npos; });
}

TEST(Browser, PassesAGoodPageAndTakesItsScreenshot) {
  ASSERT_TRUE(ChromiumAvailable()) << "apt-get install chromium";
  const fs::path dir = PageFolder("browser_good");
  WriteText(dir / "index.html", R"(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>good</title>
<style>body { background: #fff; } h1 { color: #123; }</style></head>
<body><h1>Calibration report</h1>
<img src="images/good.png" width="300" height="200" alt="good">
<div style="height: 3000px"></div>
<img src="images/good.png" loading="lazy" alt="lazy, far below the fold">
<script>console.log("all fine");</script>
</body></html>)");
  BrowserOptions options;
  options.window_width_px = 800;
  options.window_height_px = 600;
  options.screenshot = dir / "screenshot.png";
  const BrowserResult result = LoadPage(dir / "index.html", options);
  EXPECT_TRUE(result.Ok()) << result.Summary();
  EXPECT_TRUE(Contains(result.console_log, "all fine")) << result.chromium_stderr;
  const cv::Mat shot = cv::imread(options.screenshot.string());
  ASSERT_FALSE(shot.empty());
  EXPECT_EQ(shot.cols, 800);
  EXPECT_EQ(shot.rows, 600);
  // The image (BGR 30, 160, 220 scaled to 300x200) is visible in the screenshot.
  int image_pixels = 0;
  for (int y = 0; y < shot.rows; ++y)
    for (int x = 0; x < shot.cols; ++x)
      image_pixels += shot.at<cv::Vec3b>(y, x) == cv::Vec3b(30, 160, 220);
  EXPECT_GT(image_pixels, 300 * 200 / 2);
  std::printf("chromium page load: %.2f s\n", result.wall_s);
}

TEST(Browser, CatchesAMissingImageAndConsoleErrors) {
  ASSERT_TRUE(ChromiumAvailable()) << "apt-get install chromium";
  const fs::path dir = PageFolder("browser_bad");
  WriteText(dir / "index.html", R"(<!DOCTYPE html>
<html><head><title>bad</title></head>
<body><img src="images/good.png"><img src="images/missing.png">
<img src="images/truncated.png">
<script>console.error("boom: cost curve missing", 42);</script>
<script>window.setTimeout(function () { null.crash(); }, 10);</script>
</body></html>)");
  WriteText(dir / "images" / "truncated.png", "\x89PNG not really");
  const BrowserResult result = LoadPage(dir / "index.html");
  EXPECT_TRUE(result.finished) << result.Summary();
  EXPECT_FALSE(result.Ok());
  EXPECT_EQ(result.broken_images.size(), 2u) << result.Summary();
  EXPECT_TRUE(Contains(result.broken_images, "images/missing.png")) << result.Summary();
  EXPECT_TRUE(Contains(result.broken_images, "images/truncated.png")) << result.Summary();
  EXPECT_FALSE(Contains(result.broken_images, "good.png")) << result.Summary();
  EXPECT_TRUE(Contains(result.console_errors, "boom: cost curve missing 42")) << result.Summary();
  EXPECT_TRUE(Contains(result.console_errors, "Uncaught TypeError")) << result.Summary();
}

TEST(Browser, CatchesAHorizontalScrollAndAPairSplitAcrossRows) {
  ASSERT_TRUE(ChromiumAvailable()) << "apt-get install chromium";
  const fs::path dir = PageFolder("browser_layout");
  const std::string pair = R"(<figure><img src="images/good.png" alt="a"></figure>
<figure><img src="images/good.png" alt="b"></figure>)";
  WriteText(dir / "side_by_side.html",
            "<!DOCTYPE html><html><head><style>.grid2 { display: grid; grid-template-columns: 1fr 1fr; }"
            "</style></head><body><div class=\"grid2\">" + pair + "</div></body></html>");
  WriteText(dir / "split.html",
            "<!DOCTYPE html><html><head><style>.grid2 { display: grid; grid-template-columns: 1fr; }"
            "</style></head><body><div class=\"grid2\" id=\"overlays\">" + pair +
                "</div><div style=\"width: 3000px\">wide</div></body></html>");
  BrowserOptions options;
  options.window_width_px = 1280;
  const BrowserResult good = LoadPage(dir / "side_by_side.html", options);
  EXPECT_TRUE(good.Ok()) << good.Summary();
  const BrowserResult bad = LoadPage(dir / "split.html", options);
  EXPECT_TRUE(bad.finished) << bad.Summary();
  EXPECT_FALSE(bad.Ok());
  ASSERT_EQ(bad.layout_problems.size(), 2u) << bad.Summary();
  EXPECT_TRUE(Contains(bad.layout_problems, "px wide in a 1280 px window")) << bad.Summary();
  EXPECT_TRUE(Contains(bad.layout_problems, "grid 0 (overlays): items 0 and 1 are not side by side"))
      << bad.Summary();
}

TEST(Browser, ReportsAPageThatDoesNotLoad) {
  ASSERT_TRUE(ChromiumAvailable()) << "apt-get install chromium";
  EXPECT_THROW(LoadPage(ScratchDir("browser_none") / "absent.html"), std::runtime_error);
}

}  // namespace
}  // namespace roadcalib::test
