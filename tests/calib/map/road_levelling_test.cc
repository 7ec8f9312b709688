// Levelling the odometry on the road: a simulated drive's odometry made to wander in height is
// levelled back to the truth by the road its scans see; the realistic drive's INS wander is
// taken out where the camera needs it (between an image and the sweeps of its road); an exact
// odometry is left alone.
#include "calib/map/road_levelling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "calib/io/kitti_raw.h"
#include "tests/render/sim/sim_test_drive.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

// The drive with its odometry raised by `wave(t)` (the scans are placed with it, as with an
// INS whose height wanders).
template <typename Wave>
Drive WithHeightError(const Drive& drive, Wave wave) {
  std::vector<Eigen::Isometry3d> poses = drive.trajectory.poses();
  const std::vector<double>& times = drive.trajectory.times_s();
  for (std::size_t i = 0; i < poses.size(); ++i) poses[i].translation().z() += wave(times[i]);
  Drive changed = drive;
  changed.trajectory = drive.trajectory.WithPoses(std::move(poses));
  return changed;
}

// The height of `drive`'s LiDAR against `truth`'s at times t and t + lag, as the camera at t and
// the sweeps of its road at t + lag see it: the change of the height error over the lag.
std::vector<double> HeightErrorChanges(const Drive& drive, const Drive& truth, double lag_s) {
  std::vector<double> changes;
  const Eigen::Isometry3d& T_vehicle_lidar = truth.lidars[0].T_vehicle_lidar;
  const auto error = [&](double t) {
    return (drive.trajectory.T_world_vehicle(t) * T_vehicle_lidar).translation().z() -
           (truth.trajectory.T_world_vehicle(t) * T_vehicle_lidar).translation().z();
  };
  for (double t = truth.trajectory.StartTime() + 0.5; t + lag_s < truth.trajectory.EndTime() - 0.5;
       t += 0.1) {
    changes.push_back(error(t + lag_s) - error(t));
  }
  return changes;
}

double Rms(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return values.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(values.size()));
}

double MaxAbs(const std::vector<double>& values) {
  double m = 0.0;
  for (double v : values) m = std::max(m, std::abs(v));
  return m;
}

TEST(RoadLevelling, LevelsAnOdometryWhoseHeightWanders) {
  const Drive& truth = sim::test::CalibrationTestDrive().drive;
  // 3 cm with a period of 3 s: over the 1-2 s between an image and the sweeps of its road, up
  // to 6 cm of height between the camera and the map. Two whole periods over the drive, so that
  // the error has no trend over it (a trend is the odometry's, and kept).
  const Drive drive =
      WithHeightError(truth, [](double t) { return 0.03 * std::cos(2.0 * M_PI * t / 3.0); });
  RoadLevellingOptions options;
  options.enabled = true;
  const RoadLevellingReport report = LevelOnRoad(drive, 0, options);
  ASSERT_TRUE(report.applied) << report.message;
  const Drive levelled = WithLevelledTrajectory(drive, report);
  for (const double lag : {1.0, 2.0}) {
    const std::vector<double> before = HeightErrorChanges(drive, truth, lag);
    const std::vector<double> after = HeightErrorChanges(levelled, truth, lag);
    std::printf("lag %.0f s: height error change rms %.4f -> %.4f m, max %.4f -> %.4f m\n", lag,
                Rms(before), Rms(after), MaxAbs(before), MaxAbs(after));
    EXPECT_GT(Rms(before), 0.02);
    EXPECT_LT(Rms(after), 0.2 * Rms(before));
    EXPECT_LT(MaxAbs(after), 0.01);
  }
  EXPECT_LT(report.spread_after_m, 0.5 * report.spread_before_m)
      << report.spread_before_m << " -> " << report.spread_after_m;
}

TEST(RoadLevelling, LeavesAnExactOdometryAlone) {
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  RoadLevellingOptions options;
  options.enabled = true;
  const RoadLevellingReport report = LevelOnRoad(drive, 0, options);
  std::printf("rms %.4f max %.4f m, tilt %.4f deg; spread %.4f -> %.4f m\n", report.rms_height_m,
              report.max_height_m, report.max_tilt_deg, report.spread_before_m,
              report.spread_after_m);
  EXPECT_GT(report.scans, 40u);
  EXPECT_FALSE(report.applied) << "an exact odometry's road already agrees: nothing to level";
  EXPECT_LT(report.max_height_m, 0.003);
  EXPECT_LT(report.max_tilt_deg, 0.02);
}

TEST(RoadLevelling, TakesTheInsWanderOutBetweenAnImageAndTheSweepsOfItsRoad) {
  // The realistic drive is the ideal one's path with an INS's error (a centimetre of wander, 4-20
  // s periods), traffic and per-laser gains. Over its 6 s much of the wander is a trend, which
  // the levelling leaves to the odometry (a LiDAR's cone of elevations looks the same); what it
  // takes out is the rest.
  const Drive& drive = sim::test::RealisticTestDrive().drive;
  const Drive& truth = sim::test::CalibrationTestDrive().drive;
  RoadLevellingOptions options;
  options.enabled = true;
  const RoadLevellingReport report = LevelOnRoad(drive, 0, options);
  ASSERT_TRUE(report.applied) << report.message;
  const Drive levelled = WithLevelledTrajectory(drive, report);
  // The odometry's height error and its straight-line trend over the distance driven.
  const Eigen::Isometry3d& T_vehicle_lidar = truth.lidars[0].T_vehicle_lidar;
  const auto error = [&](const Drive& d, double t) {
    return (d.trajectory.T_world_vehicle(t) * T_vehicle_lidar).translation().z() -
           (truth.trajectory.T_world_vehicle(t) * T_vehicle_lidar).translation().z();
  };
  Eigen::Matrix2d AtA = Eigen::Matrix2d::Zero();
  Eigen::Vector2d Atz = Eigen::Vector2d::Zero();
  for (const double t : report.times_s) {
    const Eigen::Vector2d row(1.0, truth.trajectory.DistanceAtM(t));
    AtA += row * row.transpose();
    Atz += row * error(drive, t);
  }
  const Eigen::Vector2d trend = AtA.ldlt().solve(Atz);
  const auto wander = [&](const Drive& d, double t) {
    return error(d, t) - trend.dot(Eigen::Vector2d(1.0, truth.trajectory.DistanceAtM(t)));
  };
  for (const double lag : {1.0, 3.0}) {
    std::vector<double> before, after;
    for (double t = truth.trajectory.StartTime() + 0.5;
         t + lag < truth.trajectory.EndTime() - 0.5; t += 0.1) {
      before.push_back(wander(drive, t + lag) - wander(drive, t));
      after.push_back(wander(levelled, t + lag) - wander(levelled, t));
    }
    std::printf("lag %.0f s: the wander's change (less its trend) rms %.4f -> %.4f m, max %.4f -> "
                "%.4f m\n", lag, Rms(before), Rms(after), MaxAbs(before), MaxAbs(after));
    EXPECT_LT(Rms(after), 0.5 * Rms(before));
  }
}


// Fields of a KITTI oxts line: the altitude (m) and the vertical velocity (m/s).
constexpr int kOxtsAltitude = 2;
constexpr int kOxtsVelocityUp = 10;

std::vector<double> OxtsField(const std::filesystem::path& drive_folder, std::size_t samples,
                              int field) {
  std::vector<double> values;
  for (std::size_t i = 0; i < samples; ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%010zu.txt", i);
    std::ifstream file(drive_folder / "oxts" / "data" / name);
    double value = 0.0;
    for (int k = 0; k <= field && file >> value; ++k) {
    }
    values.push_back(value);
  }
  return values;
}

// Less its least-squares straight line over t.
std::vector<double> Detrended(const std::vector<double>& t, std::vector<double> v) {
  Eigen::Matrix2d AtA = Eigen::Matrix2d::Zero();
  Eigen::Vector2d Atv = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Eigen::Vector2d row(1.0, t[i] - t.front());
    AtA += row * row.transpose();
    Atv += row * v[i];
  }
  const Eigen::Vector2d line = AtA.ldlt().solve(Atv);
  for (std::size_t i = 0; i < t.size(); ++i) v[i] -= line.dot(Eigen::Vector2d(1.0, t[i] - t.front()));
  return v;
}

TEST(RoadLevelling, OnDrive0013FollowsTheOxtsOwnVerticalVelocity) {
  // KITTI's OXTS blends GPS into its altitude (0013: 0.15 m position accuracy, no RTK fix), and
  // the published altitude wanders about the integral of the unit's own vertical velocity by
  // about a decimetre over seconds. The road, seen by the rear half of the scans alone, levels
  // the trajectory onto that integral: its correction is the altitude's wander, reversed.
  DriveLoadOptions load;
  load.lidar_azimuth_deg = AzimuthRange::Parse("90:270");
  const std::filesystem::path folder = test::KittiRawDrive("0013");
  const Drive drive = LoadKittiRawDrive(folder, load);
  RoadLevellingOptions options;
  options.enabled = true;
  const RoadLevellingReport report = LevelOnRoad(drive, 0, options);
  ASSERT_TRUE(report.applied) << report.message;
  const std::vector<double>& times = drive.trajectory.times_s();
  const std::vector<double> altitude = OxtsField(folder, times.size(), kOxtsAltitude);
  const std::vector<double> velocity_up = OxtsField(folder, times.size(), kOxtsVelocityUp);
  std::vector<double> wander(times.size(), 0.0);  // altitude less the integrated velocity
  double integral = 0.0;
  for (std::size_t i = 1; i < times.size(); ++i) {
    integral += 0.5 * (velocity_up[i] + velocity_up[i - 1]) * (times[i] - times[i - 1]);
    wander[i] = altitude[i] - altitude[0] - integral;
  }
  wander = Detrended(times, wander);
  std::vector<double> correction, disagreement;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const auto after = std::lower_bound(report.times_s.begin(), report.times_s.end(), times[i]);
    if (after == report.times_s.begin() || after == report.times_s.end()) continue;
    const auto j = static_cast<std::size_t>(after - report.times_s.begin());
    const double w = (times[i] - report.times_s[j - 1]) / (report.times_s[j] - report.times_s[j - 1]);
    correction.push_back((1.0 - w) * report.corrections[j - 1].x() + w * report.corrections[j].x());
    disagreement.push_back(correction.back() + wander[i]);
  }
  ASSERT_GT(correction.size(), times.size() / 2);
  double mean = 0.0;
  for (double d : disagreement) mean += d / static_cast<double>(disagreement.size());
  for (double& d : disagreement) d -= mean;
  std::printf("the altitude's wander rms %.4f m; the levelling's correction plus it rms %.4f m\n",
              Rms(wander), Rms(disagreement));
  EXPECT_GT(Rms(wander), 0.05);
  EXPECT_LT(Rms(disagreement), 0.3 * Rms(wander));
}

}  // namespace
}  // namespace roadcalib
