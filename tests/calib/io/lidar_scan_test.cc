#include "calib/io/lidar_scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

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

}  // namespace
}  // namespace roadcalib
