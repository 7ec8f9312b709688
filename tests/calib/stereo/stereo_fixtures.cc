#include "tests/calib/stereo/stereo_fixtures.h"

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "calib/io/native_drive.h"
#include "render/sim/simulate.h"
#include "tests/test_support.h"

namespace roadcalib::test {

const Drive& StraightDrive() { return sim::test::StraightTestDrive().drive; }

const Drive& PlainAsphaltDrive() {
  static const Drive drive = [] {
    const std::filesystem::path folder = ScratchDir("stereo_plain_asphalt");
    // The straight scene's road, curbs and surroundings without any paint.
    const std::filesystem::path scene = folder / "plain_asphalt.yaml";
    std::ofstream(scene) << R"(name: plain_asphalt
seed: 11
road:
  centerline:
    - straight_m: 120
  width_left_m: 5.5
  width_right_m: 5.5
  curb_height_m: 0.15
  sidewalk_width_m: 3.0
drive_offset_m: -1.75
buildings: {setback_m: 0.5, height_m: [6, 18], width_m: [8, 20], gap_m: [1, 6], depth_m: 10}
poles: {spacing_m: 25, phase_m: 12, height_m: 6}
trees: {spacing_m: 14, phase_m: 5, trunk_height_m: 2.5, crown_radius_m: 1.6}
sun: {azimuth_deg: 125, elevation_deg: 35}
)";
    sim::SimulationOptions options;
    options.scene_file = scene;
    options.out_folder = folder / "drive";
    options.seed = 5;
    options.duration_s = 1.0;
    options.image_scale = 0.5;
    options.start_m = 40.0;
    const sim::SimulationResult result = sim::Simulate(options);
    return LoadNativeDrive(result.folder, DriveLoadOptions{});
  }();
  return drive;
}

void TruePlane(const Drive& drive, Eigen::Vector3d* normal, double* distance_m) {
  const Eigen::Isometry3d& T_cam_vehicle = drive.ground_truth_T_cam_vehicle.value();
  *normal = T_cam_vehicle.linear() * Eigen::Vector3d::UnitZ();
  *distance_m = -normal->dot(T_cam_vehicle.translation());
}

Eigen::Vector2d TrueVanishingPoint(const Drive& drive) {
  const Eigen::Isometry3d& T_cam_vehicle = drive.ground_truth_T_cam_vehicle.value();
  const Eigen::Vector3d forward_cam = T_cam_vehicle.linear() * Eigen::Vector3d::UnitX();
  return drive.stereo.camera.Project(forward_cam).value();
}

cv::Mat TruthMask(const Drive& drive, const std::string& kind, int frame_index) {
  const std::filesystem::path path = TruthImagePath(drive, kind, frame_index);
  cv::Mat mask = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  EXPECT_FALSE(mask.empty()) << path;
  return mask;
}

double MaskIou(const cv::Mat& a, const cv::Mat& b) {
  const cv::Mat set_a = a != 0;
  const cv::Mat set_b = b != 0;
  const double both = cv::countNonZero(set_a & set_b);
  const double either = cv::countNonZero(set_a | set_b);
  return either > 0.0 ? both / either : 0.0;
}

}  // namespace roadcalib::test
