#include "tests/report/report_test_fixture.h"

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <sstream>

#include "tests/render/sim/sim_test_drive.h"

namespace roadcalib::test {
namespace {

CalibratedDrive Calibrated(const Drive& drive) {
  CalibratedDrive c;
  c.drive = &drive;
  c.options = FastReportOptions();
  c.result = Calibrate(drive, drive.initial_T_cam_vehicle, c.options);
  c.record = RecordFor(drive, c.options);
  return c;
}

}  // namespace

CalibrationOptions FastReportOptions() {
  CalibrationOptions options;
  options.sweep.steps_per_side = 3;
  options.max_restarts = 1;  // the default budgets: with fewer the optimiser stops unconverged
  return options;
}

const CalibratedDrive& CalibratedTestDrive() {
  static const CalibratedDrive c = Calibrated(sim::test::CalibrationTestDrive().drive);
  return c;
}

const CalibratedDrive& FailedTestDrive() {
  static const CalibratedDrive c = Calibrated(sim::test::StraightTestDrive().drive);
  return c;
}

CalibrationRecord RecordFor(const Drive& drive, const CalibrationOptions& options) {
  CalibrationRecord record;
  record.drive_name = drive.name;
  record.drive_source = drive.source;
  record.format = ToString(drive.format);
  record.camera_name = drive.camera_name;
  record.initial_guess_source = drive.initial_guess_source;
  record.ground_truth_T_cam_vehicle = drive.ground_truth_T_cam_vehicle;
  for (const LidarSensor& lidar : drive.lidars) record.T_vehicle_lidar.emplace_back(lidar.name, lidar.T_vehicle_lidar);
  record.version = "test";
  record.loader.format = "native";
  record.options = options;
  return record;
}

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> ImageSources(const std::string& html) {
  std::vector<std::string> sources;
  const std::regex img("<img[^>]*\\ssrc=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it) {
    sources.push_back((*it)[1]);
  }
  return sources;
}

std::vector<std::string> UnresolvedImages(const std::string& html, const std::filesystem::path& dir) {
  std::vector<std::string> bad;
  for (const std::string& src : ImageSources(html)) {
    const bool relative = src.find(':') == std::string::npos && !src.empty() && src[0] != '/';
    if (!relative || cv::imread((dir / src).string()).empty()) bad.push_back(src);
  }
  return bad;
}

int Count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++n;
  return n;
}

}  // namespace roadcalib::test
