// The local map of a simulated drive against the simulator's truth: rendered with the true
// extrinsic, the map's bright (painted) discs land on the image's painted pixels, and clearly
// less so 0.2 m or 2 degrees off; and its markings stand as proud of the asphalt as the scene's.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/io/native_drive.h"
#include "calib/map/local_map.h"
#include "render/disc_raycaster.h"
#include "render/geometry/rigid_transform.h"
#include "tests/render/sim/sim_test_drive.h"

namespace roadcalib {
namespace {

// Overlap of the map's paint and the image's paint on the road: intersection over union of the
// pixels where the rendered map is bright (paint is retro-reflective) and the pixels the
// simulator's paint mask marks, both inside its road mask.
double PaintOverlap(const RenderedView& view, const cv::Mat& paint_mask, const cv::Mat& road_mask) {
  int both = 0, either = 0;
  for (int v = 0; v < view.valid.rows; ++v) {
    for (int u = 0; u < view.valid.cols; ++u) {
      if (!road_mask.at<uchar>(v, u)) continue;
      const bool lidar = view.valid.at<uchar>(v, u) && view.intensity.at<float>(v, u) > 0.6F;
      const bool camera = paint_mask.at<uchar>(v, u) != 0;
      both += lidar && camera;
      either += lidar || camera;
    }
  }
  return either > 0 ? static_cast<double>(both) / either : 0.0;
}

TEST(SimulatedMap, PaintedDiscsLandOnPaintedPixelsOnlyAtTheTruth) {
  const Drive& drive = sim::test::StraightTestDrive().drive;
  ASSERT_TRUE(drive.ground_truth_T_cam_vehicle);
  const std::vector<std::size_t> frames = {4, 9};
  std::vector<double> times;
  for (std::size_t f : frames) times.push_back(drive.frames.at(f).timestamp_s);
  const LocalMap map = BuildLocalMap(drive, times, LocalMapOptions{});
  const EmbreeDevice device;
  const DiscRaycaster raycaster(device, map.points);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const StereoFrame& frame = drive.frames[frames[k]];
    const cv::Mat paint = cv::imread(TruthImagePath(drive, "paint_mask", frame.frame_index).string(),
                                     cv::IMREAD_GRAYSCALE);
    const cv::Mat road = cv::imread(TruthImagePath(drive, "road_mask", frame.frame_index).string(),
                                    cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(paint.empty());
    ASSERT_FALSE(road.empty());
    const Eigen::Isometry3d T_vehicle_world = drive.trajectory.T_world_vehicle(times[k]).inverse();
    const auto overlap_at = [&](const Eigen::Isometry3d& T_cam_vehicle) {
      return PaintOverlap(
          raycaster.Render(drive.stereo.camera, T_cam_vehicle * T_vehicle_world, RenderOptions{}),
          paint, road);
    };
    const double truth = overlap_at(*drive.ground_truth_T_cam_vehicle);
    // Measured 0.41-0.42: the short drive maps only part of the paint the image shows.
    EXPECT_GT(truth, 0.35) << "frame " << frame.frame_index;
    for (int axis = 0; axis < 6; ++axis) {
      for (double sign : {-1.0, 1.0}) {
        Vector6d delta = Vector6d::Zero();
        delta[axis] = sign * (axis < 3 ? 0.2 : 2.0 * M_PI / 180.0);
        // Offsets in the vehicle frame: T_cam_vehicle * delta moves the camera on the vehicle.
        const double off = overlap_at(*drive.ground_truth_T_cam_vehicle * FromXyzRpy(delta));
        // Along the road (x) only dash ends, the stop line and the crosswalk's edges move, so
        // the overlap drops less there (measured 2 to 20 %) than across it (> 0.1).
        const double bound = axis == 0 ? 0.99 * truth : truth - 0.1;
        EXPECT_LT(off, bound) << "frame " << frame.frame_index << " axis " << axis << " sign "
                              << sign << ": truth " << truth;
      }
    }
  }
}

TEST(SimulatedMap, KeepsTheMarkingsAsProudOfTheAsphaltAsTheSimulatorMadeThem) {
  // The scene's markings are 2 mm slabs, under the LiDAR's 2 cm range noise. The relief the
  // snapping keeps, the fitted slope times the mean intensity of paint less that of asphalt over
  // the whole map, is measured at 1.05 mm: that mean contrast also counts bright curb faces and
  // dim far paint, so it understates the relief of the paint itself (README). Flattened
  // (keep_marking_relief off), it is 0.
  const Drive& drive = sim::test::StraightTestDrive().drive;
  const std::vector<double> times = {drive.frames.at(4).timestamp_s, drive.frames.at(9).timestamp_s};
  LocalMapOptions options;
  options.discs.keep_marking_relief = true;
  const LocalMap map = BuildLocalMap(drive, times, options);
  double paint = 0.0, asphalt = 0.0;
  int paint_count = 0;
  for (float intensity : map.points.intensity) {
    (intensity > 0.6F ? paint : asphalt) += intensity;
    paint_count += intensity > 0.6F ? 1 : 0;
  }
  const double contrast = paint / paint_count - asphalt / (map.points.size() - paint_count);
  const double relief_m = map.surface.relief_m_per_intensity * contrast;
  EXPECT_GT(relief_m, 0.0005);
  EXPECT_LT(relief_m, 0.0025);
  options.discs.keep_marking_relief = false;
  EXPECT_EQ(BuildLocalMap(drive, times, options).surface.relief_m_per_intensity, 0.0);
}

}  // namespace
}  // namespace roadcalib
