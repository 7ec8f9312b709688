// Simulated drives: what they contain, that the LiDARs never see what the camera sees at the
// same instant, that the accumulated map lands on the image's paint with the true extrinsic,
// and that one seed gives one set of bytes.
#include "render/sim/simulate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "calib/io/native_drive.h"
#include "render/geometry/rigid_transform.h"
#include "render/sim/sim_scene.h"
#include "tests/render/sim/sim_test_drive.h"
#include "tests/test_support.h"

namespace roadcalib::sim {
namespace {

namespace fs = std::filesystem;
using test::StraightTestDrive;

struct WorldPoint {
  Eigen::Vector3d p_world;
  float intensity;
};

// Paper eq. 1-3: every scan point moved into the world by the (true) trajectory at its time.
std::vector<WorldPoint> AccumulateMap(const Drive& drive) {
  std::vector<WorldPoint> map;
  for (const ScanRecord& record : drive.scans) {
    const LidarScan scan = drive.LoadScan(record);
    const Eigen::Isometry3d& T_vehicle_lidar = drive.lidars[record.lidar_index].T_vehicle_lidar;
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const double t = record.timestamp_s + scan.time_offset_s[i];
      map.push_back({drive.trajectory.T_world_vehicle(t) * T_vehicle_lidar *
                         scan.points_lidar[i].cast<double>(),
                     scan.intensity[i]});
    }
  }
  return map;
}

std::string ReadBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Relative path -> bytes of every file under a folder.
std::map<std::string, std::string> FolderBytes(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file()) {
      files[fs::relative(entry.path(), folder).string()] = ReadBytes(entry.path());
    }
  }
  return files;
}

TEST(Simulate, WritesALoadableDriveWithTruth) {
  const test::TestDrive& t = StraightTestDrive();
  const Drive& drive = t.drive;
  EXPECT_EQ(drive.name, "straight_crosswalk");
  EXPECT_EQ(t.result.frames, 25);
  EXPECT_EQ(drive.frames.size(), 25u);
  EXPECT_EQ(drive.stereo.camera.width, 640);
  EXPECT_EQ(drive.stereo.camera.height, 280);
  EXPECT_NEAR(drive.stereo.BaselineM(), 0.5, 1e-12);
  EXPECT_TRUE(drive.stereo.PartnerIsRight());
  ASSERT_EQ(drive.lidars.size(), 2u);
  // Two LiDARs at 10 Hz over 2.5 s, staggered: 24 or 25 revolutions each.
  EXPECT_GE(drive.scans.size(), 48u);
  EXPECT_EQ(t.result.scans, drive.scans.size());
  EXPECT_GT(t.result.points, 48u * 5000u);
  ASSERT_TRUE(drive.ground_truth_T_cam_vehicle.has_value());
  EXPECT_TRUE(drive.ground_truth_T_cam_vehicle->isApprox(t.result.T_cam_vehicle, 1e-12));
  // Odometry at 100 Hz covering every frame and scan.
  EXPECT_NEAR(drive.trajectory.times_s()[1] - drive.trajectory.times_s()[0], 0.01, 1e-9);
  EXPECT_GE(drive.trajectory.EndTime(), drive.scans.back().timestamp_s + 0.1);
  // The camera looks forward, 1.6 m above the road.
  const Eigen::Isometry3d T_vehicle_cam = t.result.T_cam_vehicle.inverse();
  EXPECT_NEAR(T_vehicle_cam.translation().z(), 1.6, 1e-9);
  EXPECT_GT((T_vehicle_cam.linear() * Eigen::Vector3d::UnitZ()).x(), 0.99);
  // Scans carry per-point time within one revolution.
  const LidarScan scan = drive.LoadScan(drive.scans[3]);
  ASSERT_TRUE(scan.HasPointTime());
  const auto [lo, hi] = std::minmax_element(scan.time_offset_s.begin(), scan.time_offset_s.end());
  EXPECT_GE(*lo, 0.0f);
  EXPECT_LT(*hi, 0.1f);
  EXPECT_GT(*hi - *lo, 0.05f);
}

TEST(Simulate, InitialGuessIsTheTruthMovedWithinTheBounds) {
  const test::TestDrive& t = StraightTestDrive();
  const Eigen::Isometry3d T_true = t.result.T_cam_vehicle.inverse();  // T_vehicle_cam
  const Eigen::Isometry3d T_guess = t.drive.initial_T_cam_vehicle.inverse();
  const Eigen::Vector3d dt = T_guess.translation() - T_true.translation();
  Eigen::Isometry3d dR = Eigen::Isometry3d::Identity();
  dR.linear() = T_guess.linear() * T_true.linear().transpose();
  const Vector6d drpy = ToXyzRpy(dR);
  double largest_rotation = 0.0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(std::abs(dt[i]), 0.3 + 1e-12);
    EXPECT_LE(std::abs(drpy[3 + i]), 3.0 * M_PI / 180.0 + 1e-9);
    largest_rotation = std::max(largest_rotation, std::abs(drpy[3 + i]));
  }
  EXPECT_GT(dt.norm(), 0.01);  // it is moved
  EXPECT_GT(largest_rotation, 0.1 * M_PI / 180.0);
  // Over many seeds the offsets fill the box and never leave it.
  double max_t = 0.0;
  double max_r = 0.0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Eigen::Isometry3d g = PerturbedGuess(t.result.T_cam_vehicle, seed, 0.3, 3.0).inverse();
    Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
    r.linear() = g.linear() * T_true.linear().transpose();
    const Vector6d v = ToXyzRpy(r);
    max_t = std::max(max_t, (g.translation() - T_true.translation()).cwiseAbs().maxCoeff());
    max_r = std::max(max_r, v.tail<3>().cwiseAbs().maxCoeff());
  }
  EXPECT_LE(max_t, 0.3);
  EXPECT_GT(max_t, 0.27);
  EXPECT_LE(max_r, 3.0 * M_PI / 180.0 + 1e-9);
  EXPECT_GT(max_r, 2.7 * M_PI / 180.0);
}

TEST(Simulate, RoadMaskTruthIsWrittenForEveryFrame) {
  const test::TestDrive& t = StraightTestDrive();
  for (const StereoFrame& frame : t.drive.frames) {
    const cv::Mat mask = cv::imread(
        TruthImagePath(t.drive, "road_mask", frame.frame_index).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(mask.empty()) << frame.frame_index;
    ASSERT_EQ(mask.type(), CV_8U);
    ASSERT_EQ(mask.cols, 640);
    // Road fills the bottom centre and none of the sky.
    const double bottom = cv::mean(mask(cv::Rect(220, 250, 200, 30)))[0];
    const double top = cv::mean(mask(cv::Rect(0, 0, 640, 60)))[0];
    EXPECT_GT(bottom, 250.0) << frame.frame_index;
    EXPECT_EQ(top, 0.0) << frame.frame_index;
    const double fraction = cv::countNonZero(mask) / static_cast<double>(mask.total());
    EXPECT_GT(fraction, 0.15);
    EXPECT_LT(fraction, 0.6);
    const cv::Mat paint = cv::imread(
        TruthImagePath(t.drive, "paint_mask", frame.frame_index).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(paint.empty());
    EXPECT_GT(cv::countNonZero(paint), 200);
    // Paint is road.
    cv::Mat paint_off_road;
    cv::bitwise_and(paint, 255 - mask, paint_off_road);
    EXPECT_EQ(cv::countNonZero(paint_off_road), 0);
  }
  // The image itself: the road darker than the sky, paint brighter than the asphalt around.
  const cv::Mat image = t.drive.LoadImage(t.drive.frames[5]);
  const cv::Mat mask =
      cv::imread(TruthImagePath(t.drive, "road_mask", 5).string(), cv::IMREAD_UNCHANGED);
  const cv::Mat paint =
      cv::imread(TruthImagePath(t.drive, "paint_mask", 5).string(), cv::IMREAD_UNCHANGED);
  const double paint_grey = cv::mean(image, paint)[0];
  const double asphalt_grey = cv::mean(image, mask - paint)[0];
  EXPECT_GT(paint_grey, asphalt_grey + 50.0);
  EXPECT_GT(cv::mean(image(cv::Rect(280, 0, 80, 20)))[0], asphalt_grey + 60.0);
}

// How many points of the scans taken within 0.1 s of each image project into it, with the
// true extrinsic and poses; `checked` counts the points tried.
std::size_t PointsSeenByTheCameraAtOnce(const Drive& drive, std::size_t* checked_out) {
  const Eigen::Isometry3d& T_cam_vehicle = *drive.ground_truth_T_cam_vehicle;
  std::size_t checked = 0;
  std::size_t inside = 0;
  for (const StereoFrame& frame : drive.frames) {
    const Eigen::Isometry3d T_cam_world =
        T_cam_vehicle * drive.trajectory.T_world_vehicle(frame.timestamp_s).inverse();
    for (const ScanRecord& record : drive.scans) {
      // Within 0.1 s of the image: the revolution [t, t + 0.1] comes that close to it.
      const double gap = std::max({record.timestamp_s - frame.timestamp_s,
                                   frame.timestamp_s - (record.timestamp_s + 0.1), 0.0});
      if (gap > 0.1) continue;
      const LidarScan scan = drive.LoadScan(record);
      const Eigen::Isometry3d& T_vehicle_lidar = drive.lidars[record.lidar_index].T_vehicle_lidar;
      for (std::size_t i = 0; i < scan.size(); ++i) {
        const double t_point = record.timestamp_s + scan.time_offset_s[i];
        const Eigen::Vector3d p_cam = T_cam_world * drive.trajectory.T_world_vehicle(t_point) *
                                      T_vehicle_lidar * scan.points_lidar[i].cast<double>();
        ++checked;
        const auto uv = drive.stereo.camera.Project(p_cam, 0.01);
        if (uv && drive.stereo.camera.Contains(*uv)) ++inside;
      }
    }
  }
  *checked_out = checked;
  return inside;
}

TEST(Simulate, NoScanPointNearAnImageInTimeProjectsIntoIt) {
  for (const test::TestDrive* t : {&StraightTestDrive(), &test::CurvedTestDrive()}) {
    std::size_t checked = 0;
    EXPECT_EQ(PointsSeenByTheCameraAtOnce(t->drive, &checked), 0u) << t->drive.name;
    EXPECT_GT(checked, 500000u) << t->drive.name;
  }
}

// The check above can fail: without the mount's forward shield the same LiDAR sees into the
// image at the same instant.
TEST(Simulate, WithoutTheMountShieldTheLidarWouldSeeTheImage) {
  const test::TestDrive& t = StraightTestDrive();
  const SimScene scene(LoadSceneDescription(t.options.scene_file));
  SimRig rig;
  LidarSpec open = rig.lidars[0];
  open.blocked_half_angle_deg = 0.0;
  const PoseAt still = [&t](double) { return t.drive.trajectory.T_world_vehicle(0.5); };
  const LidarScan scan = SimulateScan(scene, open, rig.body, still, 0.5, false, 1);
  const Eigen::Isometry3d T_cam_lidar = *t.drive.ground_truth_T_cam_vehicle * open.T_vehicle_lidar;
  std::size_t inside = 0;
  for (const Eigen::Vector3f& p : scan.points_lidar) {
    const auto uv = t.drive.stereo.camera.Project(T_cam_lidar * p.cast<double>(), 0.01);
    if (uv && t.drive.stereo.camera.Contains(*uv)) ++inside;
  }
  EXPECT_GT(inside, 1000u);
}

TEST(Simulate, AccumulatedMapPaintLandsOnImagePaint) {
  const test::TestDrive& t = StraightTestDrive();
  const Drive& drive = t.drive;
  const SimScene scene(LoadSceneDescription(t.options.scene_file));
  const std::vector<WorldPoint> map = AccumulateMap(drive);
  const PinholeCamera& camera = drive.stereo.camera;
  const Eigen::Isometry3d& T_cam_vehicle = *drive.ground_truth_T_cam_vehicle;
  std::size_t total = 0;
  std::size_t on_paint = 0;
  // Early images: the road they show is mapped by the scans of the seconds that follow.
  for (int frame_index : {0, 3, 6}) {
    const StereoFrame& frame = drive.frames[static_cast<std::size_t>(frame_index)];
    const cv::Mat paint =
        cv::imread(TruthImagePath(drive, "paint_mask", frame_index).string(), cv::IMREAD_UNCHANGED);
    cv::Mat near_paint;  // within 2 px of a paint pixel
    cv::dilate(paint, near_paint, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
    const Eigen::Isometry3d T_world_cam =
        drive.trajectory.T_world_vehicle(frame.timestamp_s) * T_cam_vehicle.inverse();
    const Eigen::Isometry3d T_cam_world = T_world_cam.inverse();
    cv::Mat overlay;
    cv::cvtColor(drive.LoadImage(frame), overlay, cv::COLOR_GRAY2BGR);
    for (const WorldPoint& point : map) {
      if (std::abs(point.p_world.z() - scene.description().road.paint_thickness_m) > 0.08) {
        continue;  // road surface only
      }
      if (!IsPaint(scene.MaterialBelow(point.p_world))) continue;
      const Eigen::Vector3d p_cam = T_cam_world * point.p_world;
      if (p_cam.z() < 4.0 || p_cam.z() > 40.0) continue;
      const auto uv = camera.Project(p_cam);
      if (!uv || !camera.Contains(*uv)) continue;
      // Only points the camera sees (not behind a parked box or a pole).
      const Eigen::Vector3d ray = (point.p_world - T_world_cam.translation()).normalized();
      const double range = (point.p_world - T_world_cam.translation()).norm();
      if (scene.OccludedAt(frame.timestamp_s, T_world_cam.translation(), ray, 0.05, range - 0.3)) {
        continue;
      }
      const int u = static_cast<int>(std::lround(uv->x()));
      const int v = static_cast<int>(std::lround(uv->y()));
      const bool hit = near_paint.at<std::uint8_t>(v, u) != 0;
      ++total;
      on_paint += hit ? 1 : 0;
      overlay.at<cv::Vec3b>(v, u) = hit ? cv::Vec3b(0, 255, 0) : cv::Vec3b(0, 0, 255);
    }
    cv::imwrite((fs::path(ROADCALIB_TEST_OUTPUT_DIR) /
                 ("sim_paint_projection_" + std::to_string(frame_index) + ".png"))
                    .string(),
                overlay);
  }
  ASSERT_GT(total, 2000u);
  std::printf("paint points within 2 px of image paint: %zu of %zu\n", on_paint, total);
  EXPECT_GT(static_cast<double>(on_paint) / static_cast<double>(total), 0.9)
      << on_paint << " of " << total << " paint points within 2 px of image paint";
}

TEST(Simulate, TopViewOfTheLidarIntensityShowsTheMarkings) {
  const test::TestDrive& t = StraightTestDrive();
  const SimScene scene(LoadSceneDescription(t.options.scene_file));
  const std::vector<WorldPoint> map = AccumulateMap(t.drive);
  // An orthographic top view, 5 cm per pixel, brightest return per pixel.
  const double resolution = 0.05;
  const Eigen::Vector2d lo(25.0, -9.0);
  const int width = 1000;
  const int height = 360;
  cv::Mat top = cv::Mat::zeros(height, width, CV_8U);
  double paint_sum = 0.0;
  double asphalt_sum = 0.0;
  std::size_t paint_n = 0;
  std::size_t asphalt_n = 0;
  for (const WorldPoint& point : map) {
    const int u = static_cast<int>((point.p_world.x() - lo.x()) / resolution);
    const int v = height - 1 - static_cast<int>((point.p_world.y() - lo.y()) / resolution);
    if (u >= 0 && u < width && v >= 0 && v < height) {
      auto& pixel = top.at<std::uint8_t>(v, u);
      pixel = std::max<std::uint8_t>(
          pixel, static_cast<std::uint8_t>(std::min(255.0f, 320.0f * point.intensity)));
    }
    if (std::abs(point.p_world.z()) > 0.08) continue;
    const Material m = scene.MaterialBelow(point.p_world);
    if (m == Material::kPaint) {
      paint_sum += point.intensity;
      ++paint_n;
    } else if (m == Material::kAsphalt) {
      asphalt_sum += point.intensity;
      ++asphalt_n;
    }
  }
  cv::imwrite((fs::path(ROADCALIB_TEST_OUTPUT_DIR) / "sim_lidar_top_view.png").string(), top);
  ASSERT_GT(paint_n, 1000u);
  ASSERT_GT(asphalt_n, 10000u);
  // Paint returns about twice what asphalt does, as on a KITTI road (render/sim/materials.cc).
  EXPECT_GT(paint_sum / paint_n, 1.6 * asphalt_sum / asphalt_n);
}

TEST(Simulate, SameSeedSameBytesOtherSeedDiffers) {
  SimulationOptions options;
  options.scene_file = test::SceneFile("curved_junction");
  options.duration_s = 0.6;
  options.image_scale = 0.25;
  options.start_m = 30.0;
  options.seed = 3;
  const fs::path scratch = roadcalib::test::ScratchDir("sim_determinism");
  options.out_folder = scratch / "a";
  Simulate(options);
  options.out_folder = scratch / "b";
  Simulate(options);
  options.out_folder = scratch / "c";
  options.seed = 4;
  Simulate(options);
  const auto a = FolderBytes(scratch / "a");
  const auto b = FolderBytes(scratch / "b");
  const auto c = FolderBytes(scratch / "c");
  ASSERT_GT(a.size(), 20u);
  EXPECT_TRUE(a == b) << "two runs with one seed differ";
  ASSERT_EQ(a.size(), c.size());
  std::size_t differing = 0;
  for (const auto& [name, bytes] : a) differing += c.at(name) != bytes ? 1 : 0;
  EXPECT_GT(differing, a.size() / 2) << "another seed should change images, scans and the guess";
  EXPECT_NE(a.at("drive.yaml"), c.at("drive.yaml"));
}

TEST(Simulate, RejectsBadOptionsAndDrivesPastTheRoad) {
  SimulationOptions options;
  options.scene_file = test::SceneFile("straight_crosswalk");
  options.out_folder = roadcalib::test::ScratchDir("sim_bad_options") / "drive";
  options.image_scale = 0.0;
  EXPECT_FALSE(options.Check());
  EXPECT_THROW(Simulate(options), std::invalid_argument);
  options.image_scale = 0.25;
  options.duration_s = 30.0;  // 300 m on a 120 m road
  try {
    Simulate(options);
    ADD_FAILURE() << "a drive past the road's end should fail";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("runs past the end"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(options.out_folder));
}

}  // namespace
}  // namespace roadcalib::sim
