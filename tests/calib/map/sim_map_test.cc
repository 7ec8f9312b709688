// The local map of a simulated drive against the simulator's truth: rendered with the true
// extrinsic, the map's bright (painted) discs land on the image's painted pixels, and clearly
// less so 0.2 m or 2 degrees off; and its markings stand as proud of the asphalt as the scene's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/io/native_drive.h"
#include "calib/map/laser_gain.h"
#include "calib/map/laser_gain.h"
#include "calib/map/local_map.h"
#include "render/sim/lidar_model.h"
#include "render/sim/scene_description.h"
#include "render/sim/sim_scene.h"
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

// The simulator's default scene has traffic: a car follows the vehicle in its lane, another
// overtakes. Accumulated, their points float over the ego lane, where nothing static stands.
struct MapCensus {
  std::size_t over_ego_lane = 0;  // 0.45-1.4 m above the ego lane: only cars put points there
  std::size_t road = 0;           // within 6 cm of the road surface, on asphalt
  std::size_t paint = 0;          // ... on paint
};

MapCensus Census(const LocalMap& map, const sim::SimScene& scene) {
  MapCensus census;
  const double lane = scene.description().drive_offset_m;
  for (std::size_t i = 0; i < map.points.size(); ++i) {
    const Eigen::Vector3d p = map.points.points_world[i].cast<double>();
    // The scene's road runs along world x from the origin: s is x, d is y. Behind the road's
    // start, where the cars were when the drive began, no image looks and no sweep came near
    // enough to see through them again.
    if (p.x() < 0.0 || p.x() > scene.description().LengthM()) continue;
    if (std::abs(p.y() - lane) < 0.85 && p.z() > 0.45 && p.z() < 1.4) ++census.over_ego_lane;
    if (std::abs(p.z()) > 0.06) continue;
    const sim::Material below = scene.MaterialBelow(p);
    census.road += below == sim::Material::kAsphalt ? 1 : 0;
    census.paint += below == sim::Material::kPaint ? 1 : 0;
  }
  return census;
}

TEST(SimulatedMap, TheFreeSpaceFilterRemovesTheTrafficsTrailsAndKeepsTheRoadAndItsMarkings) {
  const sim::test::TestDrive& t = sim::test::RealisticTestDrive();
  const sim::SimScene scene(sim::LoadSceneDescription(t.options.scene_file));
  ASSERT_FALSE(scene.description().traffic.empty());
  const std::vector<double> times = {t.drive.frames.at(10).timestamp_s};
  LocalMapOptions options;
  options.free_space.enabled = false;
  const MapCensus kept = Census(BuildLocalMap(t.drive, times, options), scene);
  options.free_space.enabled = true;
  const LocalMap filtered_map = BuildLocalMap(t.drive, times, options);
  const MapCensus filtered = Census(filtered_map, scene);
  std::printf("over the ego lane %zu -> %zu, road %zu -> %zu, paint %zu -> %zu\n",
              kept.over_ego_lane, filtered.over_ego_lane, kept.road, filtered.road, kept.paint,
              filtered.paint);
  ASSERT_GT(kept.over_ego_lane, 500u) << "the simulated traffic left no trail to remove";
  EXPECT_LT(filtered.over_ego_lane, kept.over_ego_lane / 20);
  EXPECT_GT(filtered.road, kept.road * 97 / 100);
  EXPECT_GT(filtered.paint, kept.paint * 97 / 100);
}

// Per laser, the mean over the asphalt near the path of one set of intensities against another's.
std::map<std::uint16_t, double> AsphaltRatioPerLaser(const std::vector<std::uint16_t>& laser,
                                                     const std::vector<float>& a,
                                                     const std::vector<float>& b,
                                                     const std::vector<bool>& on_asphalt) {
  std::map<std::uint16_t, std::pair<double, double>> sums;
  std::map<std::uint16_t, int> counts;
  for (std::size_t i = 0; i < laser.size(); ++i) {
    if (!on_asphalt[i]) continue;
    sums[laser[i]].first += a[i];
    sums[laser[i]].second += b[i];
    ++counts[laser[i]];
  }
  std::map<std::uint16_t, double> ratio;
  for (const auto& [id, s] : sums) {
    if (counts[id] >= 200 && s.second > 0.0) ratio[id] = s.first / s.second;
  }
  return ratio;
}

// The spread (standard deviation over the mean) of the values.
double RelativeSpread(const std::map<std::uint16_t, double>& values) {
  double sum = 0.0, sum2 = 0.0;
  for (const auto& [id, v] : values) {
    sum += v;
    sum2 += v * v;
  }
  const double n = static_cast<double>(values.size());
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
}

TEST(SimulatedMap, PerLaserNormalisationRemovesTheSimulatedGainPattern) {
  const sim::test::TestDrive& t = sim::test::RealisticTestDrive();
  const sim::SimScene scene(sim::LoadSceneDescription(t.options.scene_file));
  const sim::LidarSpec& spec = t.options.rig.lidars.front();
  ASSERT_GT(spec.laser_gain_spread, 0.0);
  const Drive& drive = t.drive;
  // The laser ids the loader gives (AssignLasers: from each ring's elevation) to the simulator's
  // beams, whose gains and offsets the test knows.
  std::map<std::uint16_t, std::size_t> beam_of;
  for (std::size_t b = 0; b < spec.elevations_deg.size(); ++b) {
    beam_of[static_cast<std::uint16_t>(std::lround((spec.elevations_deg[b] + 90.0) * 10.0))] = b;
  }
  // One LiDAR's scans, in the world by the odometry as the local map gathers them, with the
  // intensities as recorded and as they would be without the lasers' own gains and offsets.
  std::vector<Eigen::Vector3f> points, path;
  std::vector<std::uint8_t> lidar;
  std::vector<std::uint16_t> laser;
  std::vector<float> recorded, ideal;
  std::vector<bool> on_asphalt;
  for (const ScanRecord& record : drive.scans) {
    if (record.lidar_index != 0) continue;
    const LidarScan scan = drive.LoadScan(record);
    ASSERT_TRUE(scan.HasLaser());
    const Eigen::Isometry3d T_world_vehicle = drive.trajectory.T_world_vehicle(record.timestamp_s);
    const Eigen::Isometry3d T_world_lidar = T_world_vehicle * drive.lidars[0].T_vehicle_lidar;
    path.push_back(T_world_vehicle.translation().cast<float>());
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const auto beam = beam_of.find(scan.laser[i]);
      ASSERT_NE(beam, beam_of.end()) << "laser id " << scan.laser[i];
      const Eigen::Vector3d p = T_world_lidar * scan.points_lidar[i].cast<double>();
      points.push_back(p.cast<float>());
      lidar.push_back(0);
      laser.push_back(scan.laser[i]);
      recorded.push_back(scan.intensity[i]);
      ideal.push_back(static_cast<float>((scan.intensity[i] - sim::LaserOffset(spec, beam->second)) /
                                         sim::LaserGain(spec, beam->second)));
      on_asphalt.push_back(std::abs(p.z()) < 0.06 &&
                           (p - T_world_vehicle.translation()).norm() < 8.0 &&
                           scene.MaterialBelow(p) == sim::Material::kAsphalt);
    }
  }
  // The simulated pattern: each laser's asphalt as recorded against the same without its gain.
  const double pattern = RelativeSpread(AsphaltRatioPerLaser(laser, recorded, ideal, on_asphalt));
  NormaliseLaserGains(LaserGainOptions{}, points, lidar, laser, path, &recorded);
  NormaliseLaserGains(LaserGainOptions{}, points, lidar, laser, path, &ideal);
  const auto left = AsphaltRatioPerLaser(laser, recorded, ideal, on_asphalt);
  const double remaining = RelativeSpread(left);
  std::printf("per-laser pattern over the asphalt: %.3f of the mean, %.3f once normalised (%zu lasers)\n",
              pattern, remaining, left.size());
  ASSERT_GE(left.size(), 10u);
  EXPECT_GT(pattern, 0.08) << "the simulated lasers hardly differ";
  // The gains go; what is left is a smooth trend over the lasers' elevations (their offsets,
  // which a gain cannot take out, weigh more where the return is dimmer), small against the
  // markings, which return about twice what the asphalt does.
  EXPECT_LT(remaining, 0.5 * pattern);
  EXPECT_LT(remaining, 0.1);
}

}  // namespace
}  // namespace roadcalib
