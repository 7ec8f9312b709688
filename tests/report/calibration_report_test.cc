// The calibration report written from a calibration of a small simulated drive.
#include "report/calibration_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "tests/report/report_test_fixture.h"
#include "tests/test_support.h"

namespace roadcalib::test {
namespace {

namespace fs = std::filesystem;

TEST(CalibrationReport, ShowsEverySectionAndFigureOfACalibration) {
  const CalibratedDrive& c = CalibratedTestDrive();
  ASSERT_NE(c.result.status, CalibrationResult::Status::kFailed) << c.result.message;
  const fs::path dir = ScratchDir("calibration_report_full");
  const CalibrationReportSummary summary =
      WriteCalibrationReport(*c.drive, c.result, c.record, {}, dir);
  std::printf("writing the report: %.2f s\n", summary.seconds);
  ASSERT_TRUE(fs::exists(dir / "report.html"));
  for (const auto& entry : fs::directory_iterator(dir)) {  // no staging folder left
    EXPECT_EQ(entry.path().filename().string().find(kStagingPrefix), std::string::npos) << entry.path();
  }
  EXPECT_TRUE(summary.drive_figures_rendered);
  const std::string html = ReadText(dir / "report.html");
  // The result and the pictures that show whether it is right first, how it was found last.
  std::size_t previous = 0;
  for (const char* id : {"verdict", "result", "overlays", "paste", "curves", "checks",
                         "convergence", "map", "selection", "provenance"}) {
    const std::size_t at = html.find(std::string("id=\"") + id + "\"");
    ASSERT_NE(at, std::string::npos) << id;
    EXPECT_GT(at, previous) << id << " out of order";
    previous = at;
  }
  EXPECT_NE(html.find("id=\"verdict-rule\""), std::string::npos);
  EXPECT_NE(html.find("ros2 run tf2_ros static_transform_publisher"), std::string::npos);
  // Every figure: utility, cost curves, convergence, the map, and nine per chosen image.
  EXPECT_EQ(summary.figures.size(), 4 + 9 * c.result.frames.size());
  const std::vector<std::string> sources = ImageSources(html);
  EXPECT_EQ(std::set<std::string>(sources.begin(), sources.end()).size(), summary.figures.size());
  EXPECT_TRUE(UnresolvedImages(html, dir).empty());
  EXPECT_EQ(Count(html, "<figure>") + Count(html, "<figure class=\"flicker\">"),
            Count(html, "<figcaption>"));  // every figure has a caption
  // A picture opens at full size: every plain figure's image is a link to itself.
  EXPECT_EQ(Count(html, "<figure><img"), 0);
  EXPECT_EQ(Count(html, "<figure><a href=\"report_files/"), Count(html, "<figure>") - Count(html, "<figure><p"));
  // The first screen: where the camera is in words and the first chosen image before and after,
  // ahead of the result's tables.
  const std::size_t glance = html.find("id=\"glance\"");
  ASSERT_NE(glance, std::string::npos);
  EXPECT_LT(glance, html.find("id=\"result\""));
  EXPECT_NE(html.find("The camera sits ", glance), std::string::npos);
  const ChosenImageFigures first = ChosenImageFigureNames(c.result.frames.front());
  EXPECT_LT(html.find(first.overlay_final, glance), html.find("id=\"result\""));
  // Per chosen image, the edge distance in pixels before and after, and the two flickers.
  ASSERT_EQ(c.result.alignment.size(), c.result.frames.size());
  const std::size_t table = html.find("id=\"alignment\"");
  ASSERT_NE(table, std::string::npos);
  for (const ImageAlignment& a : c.result.alignment) {
    char row[160];
    std::snprintf(row, sizeof(row), "<tr><td>frame %d</td><td>%s%.1f px</td>", a.frame,
                  a.initial.clipped ? "at least " : "", a.initial.median_px);
    EXPECT_NE(html.find(row, table), std::string::npos) << row;
  }
  EXPECT_EQ(Count(html, "<figure class=\"flicker\">"), 2 * static_cast<int>(c.result.frames.size()));
  EXPECT_EQ(html.find("http://"), std::string::npos);  // offline: nothing fetched
  EXPECT_EQ(html.find("https://"), std::string::npos);
  // The verdict at the top, as the rule decides it, and the error against the ground truth.
  const Verdict verdict = JudgeCalibration(c.result);
  EXPECT_EQ(summary.verdict.level, verdict.level);
  EXPECT_NE(html.find("data-verdict=\"" + ToString(verdict.level) + "\""), std::string::npos);
  EXPECT_LT(html.find("id=\"verdict\""), html.find("id=\"result\""));
  EXPECT_NE(html.find("<b>Error against the ground truth</b>: 0."), std::string::npos);
  for (const char* part : {"T_vehicle_cam", "T_cam_vehicle", "quaternion xyzw", "Uncertainty",
                           "evaluations", "writing this report",
                           "markings' relief kept"}) {
    EXPECT_NE(html.find(part), std::string::npos) << part;
  }
  // What the fit along the road did, and how far its parabola rises.
  const AlongRoadFit& fit = c.result.along_road_fit;
  ASSERT_TRUE(fit.done);
  char fit_rise[32];
  std::snprintf(fit_rise, sizeof(fit_rise), "%.2f", fit.rise);
  const std::size_t fit_row = html.find("<tr><th>fit along the road</th><td>");
  ASSERT_NE(fit_row, std::string::npos);
  EXPECT_EQ(html.find(fit.moved ? "x moved by" : "x kept", fit_row),
            html.find("</th><td>", fit_row) + 9);
  EXPECT_NE(html.find(std::string("rises ") + (fit.moved ? "only " : "") + fit_rise, fit_row),
            std::string::npos);
  // Under the cost curves, how far each weighted term and f_sum rise over each sweep.
  ASSERT_FALSE(c.result.sweeps.empty());
  const char* const axes[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  const auto rise = [](const std::vector<double>& values) {
    return *std::max_element(values.begin(), values.end()) -
           *std::min_element(values.begin(), values.end());
  };
  const auto fixed3 = [](double value) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.3f", value);
    return std::string(text);
  };
  for (const CostSweep& sweep : c.result.sweeps) {
    std::string row = std::string("<tr><td>") + axes[sweep.axis] + "</td>";
    for (std::size_t t = 0; t < sweep.terms.size(); ++t) {
      ASSERT_EQ(c.result.final_costs.terms[t].name, sweep.names[t]);
      row += "<td>" + fixed3(c.result.final_costs.terms[t].weight * rise(sweep.terms[t])) + "</td>";
    }
    row += "<td>" + fixed3(rise(sweep.total)) + "</td></tr>";
    const std::size_t at = html.find(row);
    ASSERT_NE(at, std::string::npos) << row;
    EXPECT_GT(at, html.find("id=\"curves\"")) << row;
  }
  // The overlays differ between the initial and the final extrinsic where the estimate moved.
  const ChosenImageFigures names = ChosenImageFigureNames(c.result.frames.front());
  EXPECT_NE(ReadText(dir / "report_files" / names.overlay_initial),
            ReadText(dir / "report_files" / names.overlay_final));
  // The window enlarged on the page: a third of the image wide and a quarter high.
  const cv::Mat zoom = cv::imread((dir / "report_files" / names.zoom_final).string());
  ASSERT_FALSE(zoom.empty()) << names.zoom_final;
  EXPECT_EQ(zoom.cols, c.drive->stereo.camera.width / 3);
  EXPECT_EQ(zoom.rows, c.drive->stereo.camera.height / 4);
  EXPECT_NE(ReadText(dir / "report_files" / names.zoom_initial),
            ReadText(dir / "report_files" / names.zoom_final));
  // Photographs (the overlays, edges, vanishing lines, road mask, the map's 3D view) are JPEG,
  // charts PNG: the folder stays light.
  for (const auto& entry : fs::directory_iterator(dir / "report_files")) {
    const std::string name = entry.path().filename().string();
    const std::string head = ReadText(entry.path()).substr(0, 4);
    const bool photo = name.find("disparity") == std::string::npos &&
                       name.find("cost_curves") == std::string::npos &&
                       name.find("convergence") == std::string::npos && name.find("utility") == std::string::npos;
    if (photo) {
      EXPECT_EQ(entry.path().extension(), ".jpg") << name;
      EXPECT_EQ(head.substr(0, 3), "\xFF\xD8\xFF") << name << " is not a JPEG";
    } else {
      EXPECT_EQ(head, "\x89PNG") << name << " is not a PNG";
    }
    EXPECT_LT(fs::file_size(entry.path()), 600'000u) << name;
  }
}

TEST(CalibrationReport, AFailedCalibrationRendersAndSaysWhy) {
  const CalibratedDrive& c = FailedTestDrive();
  ASSERT_EQ(c.result.status, CalibrationResult::Status::kFailed);
  const fs::path dir = ScratchDir("calibration_report_failed");
  const CalibrationReportSummary summary = WriteCalibrationReport(*c.drive, c.result, c.record, {}, dir);
  EXPECT_EQ(summary.verdict.level, Verdict::Level::kFailed);
  const std::string html = ReadText(dir / "report.html");
  EXPECT_NE(html.find("data-verdict=\"failed\""), std::string::npos);
  EXPECT_NE(html.find("too short"), std::string::npos);
  EXPECT_NE(html.find("No image was chosen"), std::string::npos);
  EXPECT_TRUE(UnresolvedImages(html, dir).empty());
  // The map is still shown: it tells how much road the drive covers.
  EXPECT_NE(html.find("report_files/map_view.jpg"), std::string::npos);
}

TEST(CalibrationReport, ADriveWithoutGroundTruthOrMarkingRelief) {
  // As on KITTI: no truth, and a relief slope that came out negative, so nothing was kept.
  const CalibratedDrive& c = CalibratedTestDrive();
  Drive drive = *c.drive;
  drive.ground_truth_T_cam_vehicle.reset();
  CalibrationRecord record = RecordFor(drive, c.options);
  ASSERT_FALSE(record.ground_truth_T_cam_vehicle);
  CalibrationResult result = c.result;
  result.marking_relief_m_per_intensity = 0.0;
  const fs::path dir = ScratchDir("calibration_report_no_truth");
  const CalibrationReportSummary summary = WriteCalibrationReport(drive, result, record, {}, dir);
  const std::string html = ReadText(dir / "report.html");
  EXPECT_NE(html.find("unknown, the drive has no ground truth"), std::string::npos);
  EXPECT_NE(html.find("markings flattened onto the road (bright points do not stand higher"),
            std::string::npos);
  EXPECT_EQ(html.find("<th>error</th>"), std::string::npos);
  for (const std::string& reason : summary.verdict.reasons) {
    EXPECT_EQ(reason.find("ground truth"), std::string::npos) << reason;
  }
  EXPECT_TRUE(UnresolvedImages(html, dir).empty());
}

}  // namespace
}  // namespace roadcalib::test
