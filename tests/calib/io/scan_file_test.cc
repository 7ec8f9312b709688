#include "calib/io/scan_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "calib/io/input_error.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

LidarScan RandomScan(std::size_t count, bool with_time) {
  std::uniform_real_distribution<float> coordinate(-50.0F, 50.0F), unit(0.0F, 1.0F);
  LidarScan scan;
  for (std::size_t i = 0; i < count; ++i) {
    scan.points_lidar.emplace_back(coordinate(test::Random()), coordinate(test::Random()),
                                   coordinate(test::Random()));
    scan.intensity.push_back(unit(test::Random()));
    if (with_time) scan.time_offset_s.push_back(unit(test::Random()) * 0.1F);
  }
  return scan;
}

void ExpectSameScan(const LidarScan& expected, const LidarScan& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  ASSERT_EQ(expected.HasPointTime(), actual.HasPointTime());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(expected.points_lidar[i], actual.points_lidar[i]);
    EXPECT_EQ(expected.intensity[i], actual.intensity[i]);
    if (expected.HasPointTime()) {
      EXPECT_EQ(expected.time_offset_s[i], actual.time_offset_s[i]);
    }
  }
}

struct FormatCase {
  ScanFileFormat format;
  bool with_time;
  const char* file;
};

class ScanFileRoundTrip : public testing::TestWithParam<FormatCase> {};

TEST_P(ScanFileRoundTrip, WritesAndReadsTheSamePoints) {
  const FormatCase c = GetParam();
  const auto dir = test::ScratchDir(std::string("scan_round_trip_") + c.file);
  const LidarScan scan = RandomScan(1000, c.with_time);
  WriteScanFile(scan, dir / c.file, c.format);
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {  // no temporary left
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
  }
  ExpectSameScan(scan, ReadScanFile(dir / c.file, c.format));
}

INSTANTIATE_TEST_SUITE_P(
    Formats, ScanFileRoundTrip,
    testing::Values(FormatCase{ScanFileFormat::kBinXyzi, false, "xyzi.bin"},
                    FormatCase{ScanFileFormat::kBinXyzit, true, "xyzit.bin"},
                    FormatCase{ScanFileFormat::kPcd, false, "xyzi.pcd"},
                    FormatCase{ScanFileFormat::kPcd, true, "xyzit.pcd"}));

TEST(ScanFile, ReadsKittiVelodyneScan) {
  const auto file = test::KittiRawDrive("0002") / "velodyne_points/data/0000000000.bin";
  const LidarScan scan = ReadScanFile(file, ScanFileFormat::kBinXyzi);
  EXPECT_EQ(scan.size(), std::filesystem::file_size(file) / 16);
  EXPECT_EQ(CountBinPoints(file, ScanFileFormat::kBinXyzi), scan.size());
  // HDL-64E reflectance lies in 0..1 and ranges within 120 m.
  for (std::size_t i = 0; i < scan.size(); ++i) {
    ASSERT_GE(scan.intensity[i], 0.0F);
    ASSERT_LE(scan.intensity[i], 1.0F);
    ASSERT_LT(scan.points_lidar[i].norm(), 130.0F);
  }
}

TEST(ScanFile, TruncatedBinNamesTheFileAndThePointSize) {
  const auto dir = test::ScratchDir("scan_truncated");
  WriteScanFile(RandomScan(10, false), dir / "scan.bin", ScanFileFormat::kBinXyzi);
  std::filesystem::resize_file(dir / "scan.bin", 10 * 16 - 3);
  try {
    ReadScanFile(dir / "scan.bin", ScanFileFormat::kBinXyzi);
    FAIL() << "no exception";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("scan.bin"), std::string::npos) << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
    EXPECT_NE(message.find("16-byte"), std::string::npos) << message;
  }
}

TEST(ScanFile, MissingAndMalformedFilesThrowInputError) {
  const auto dir = test::ScratchDir("scan_malformed");
  EXPECT_THROW(ReadScanFile(dir / "none.bin", ScanFileFormat::kBinXyzi), InputError);
  EXPECT_THROW(ReadScanFile(dir / "none.pcd", ScanFileFormat::kPcd), InputError);
  std::ofstream(dir / "bad.pcd") << "this is not a point cloud\n";
  EXPECT_THROW(ReadScanFile(dir / "bad.pcd", ScanFileFormat::kPcd), InputError);
  // A PCD without intensity is not a LiDAR scan for roadcalib.
  std::ofstream(dir / "xyz.pcd") << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                    "WIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n"
                                    "1 2 3\n";
  try {
    ReadScanFile(dir / "xyz.pcd", ScanFileFormat::kPcd);
    FAIL() << "no exception";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("intensity"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace roadcalib
