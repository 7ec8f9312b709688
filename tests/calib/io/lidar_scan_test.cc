#include "calib/io/lidar_scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>

#include "calib/io/scan_file.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

LidarScan RingScan(int count) {
  LidarScan scan;
  for (int i = 0; i < count; ++i) {
    const double azimuth = (i + 0.5) * 2.0 * M_PI / count - M_PI;  // -180..180, off the edges
    scan.points_lidar.emplace_back(std::cos(azimuth) * 10.0, std::sin(azimuth) * 10.0, -1.7);
    scan.intensity.push_back(static_cast<float>(i));
    scan.time_offset_s.push_back(static_cast<float>(i) * 1e-4F);
  }
  return scan;
}

TEST(AzimuthRange, RearHalfKeepsPointsBehindTheSensor) {
  LidarScan scan = RingScan(360);
  CropAzimuth(AzimuthRange::Parse("90:270"), &scan);
  EXPECT_EQ(scan.size(), 180u);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    EXPECT_LE(scan.points_lidar[i].x(), 1e-6) << "a kept point lies in front";
    // Intensity and time stay attached to their point.
    EXPECT_FLOAT_EQ(scan.time_offset_s[i], scan.intensity[i] * 1e-4F);
  }
}

TEST(AzimuthRange, WrapsThroughPlusMinus180) {
  const AzimuthRange behind = AzimuthRange::Parse("150:-150");  // 60 degrees through 180
  EXPECT_TRUE(behind.Contains(179.0));
  EXPECT_TRUE(behind.Contains(-155.0));
  EXPECT_FALSE(behind.Contains(140.0));
  EXPECT_FALSE(behind.Contains(0.0));
  LidarScan scan = RingScan(360);
  CropAzimuth(behind, &scan);
  EXPECT_EQ(scan.size(), 60u);
  EXPECT_TRUE(AzimuthRange::Parse("270:90").Contains(0.0));  // counter-clockwise: the front half
  EXPECT_FALSE(AzimuthRange::Parse("270:90").Contains(180.0));
  EXPECT_TRUE(AzimuthRange::Parse("-180:180").Contains(-180.0));
  EXPECT_TRUE((AzimuthRange{150.0, 210.0}).Contains(179.0));
  EXPECT_TRUE((AzimuthRange{150.0, 210.0}).Contains(-179.0));
  EXPECT_FALSE((AzimuthRange{150.0, 210.0}).Contains(0.0));
  EXPECT_TRUE((AzimuthRange{-45.0, 45.0}).Contains(0.0));
  EXPECT_FALSE((AzimuthRange{-45.0, 45.0}).Contains(90.0));
}

TEST(AzimuthRange, RejectsMalformedText) {
  EXPECT_THROW(AzimuthRange::Parse("90"), std::invalid_argument);
  EXPECT_THROW(AzimuthRange::Parse("a:b"), std::invalid_argument);
  EXPECT_THROW(AzimuthRange::Parse("90:90"), std::invalid_argument);
  EXPECT_THROW(AzimuthRange::Parse("0:400"), std::invalid_argument);
  EXPECT_THROW(AzimuthRange::Parse("10x:20"), std::invalid_argument);
}


// KITTI's velodyne files store their points ring after ring: each of the 64 lasers gets one id,
// about the same in every scan.
TEST(AssignLasers, KittiScansGetTheirRingsFromTheFileOrder) {
  const std::filesystem::path scans = test::KittiRawDrive("0002") / "velodyne_points" / "data";
  std::set<std::uint16_t> first_ids;
  for (const char* name : {"0000000000.bin", "0000000005.bin"}) {
    LidarScan scan = ReadScanFile(scans / name, ScanFileFormat::kBinXyzi);
    AssignLasers(&scan);
    ASSERT_EQ(scan.laser.size(), scan.size());
    std::map<std::uint16_t, std::vector<double>> elevations;
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const Eigen::Vector3f& p = scan.points_lidar[i];
      elevations[scan.laser[i]].push_back(std::atan2(p.z(), std::hypot(p.x(), p.y())) * 180.0 / M_PI);
    }
    EXPECT_GE(elevations.size(), 60u);
    EXPECT_LE(elevations.size(), 70u);
    std::set<std::uint16_t> ids;
    for (auto& [id, e] : elevations) {
      ids.insert(id);
      std::sort(e.begin(), e.end());
      // The middle 90 % of a laser's points within 2 degrees of each other: elevations seen from
      // the sensor's origin spread with range, since an HDL-64E's lasers sit off its axis; two
      // rings taken for one would spread over the 64 lasers' 27 degrees.
      EXPECT_LT(e[e.size() * 95 / 100] - e[e.size() * 5 / 100], 2.0) << "laser id " << id;
    }
    if (first_ids.empty()) {
      first_ids = ids;
    } else {
      // The same lasers, ids within a few tenths of a degree (a ring's median elevation moves
      // with what it hits).
      for (const std::uint16_t id : ids) {
        const auto nearest = first_ids.lower_bound(static_cast<std::uint16_t>(id - 3));
        EXPECT_TRUE(nearest != first_ids.end() && *nearest <= id + 3) << "laser id " << id;
      }
    }
  }
}

// A file in firing order (every laser at one azimuth, then the next azimuth), as the simulator
// writes, gets its lasers by elevation.
TEST(AssignLasers, FiringOrderScansGetTheirLasersByElevation) {
  LidarScan scan;
  const double elevations_deg[] = {-15, 1, -13, 3, -11, 5, -9, 7};
  for (int step = 0; step < 900; ++step) {
    const double azimuth = -step * 0.4 * M_PI / 180.0;
    for (const double e : elevations_deg) {
      const double el = e * M_PI / 180.0;
      scan.points_lidar.emplace_back(10 * std::cos(el) * std::cos(azimuth),
                                     10 * std::cos(el) * std::sin(azimuth), 10 * std::sin(el));
      scan.intensity.push_back(0.5F);
    }
  }
  AssignLasers(&scan);
  ASSERT_EQ(scan.laser.size(), scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double e = elevations_deg[i % 8];
    EXPECT_EQ(scan.laser[i], static_cast<std::uint16_t>(std::lround((e + 90.0) * 10.0)));
  }
  // Filtering keeps each point's id with it.
  std::vector<bool> keep(scan.size(), false);
  for (std::size_t i = 1; i < scan.size(); i += 8) keep[i] = true;
  scan.Filter(keep);
  for (const std::uint16_t id : scan.laser) EXPECT_EQ(id, 910);
}

TEST(AssignLasers, LeavesAScanWithoutRingsAlone) {
  LidarScan scan = RingScan(30);  // too few points for rings
  AssignLasers(&scan);
  EXPECT_FALSE(scan.HasLaser());
}

}  // namespace
}  // namespace roadcalib

namespace roadcalib {
namespace {

TEST(CorrectElevation, RaisesEachPointsElevationKeepingRangeAndAzimuth) {
  LidarScan scan = RingScan(36);
  const LidarScan before = scan;
  CorrectElevation(0.205, &scan);
  ASSERT_EQ(scan.size(), before.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Eigen::Vector3d p = before.points_lidar[i].cast<double>();
    const Eigen::Vector3d q = scan.points_lidar[i].cast<double>();
    EXPECT_NEAR(q.norm(), p.norm(), 1e-5);
    EXPECT_NEAR(std::atan2(q.y(), q.x()), std::atan2(p.y(), p.x()), 1e-6);
    const double elevation_before = std::atan2(p.z(), std::hypot(p.x(), p.y()));
    const double elevation_after = std::atan2(q.z(), std::hypot(q.x(), q.y()));
    EXPECT_NEAR((elevation_after - elevation_before) * 180.0 / M_PI, 0.205, 1e-4);
    // The road 10 m away rises by range * sin(0.205 deg), about 3.6 cm.
    EXPECT_NEAR(q.z() - p.z(), 0.036, 0.002);
  }
}

}  // namespace
}  // namespace roadcalib
