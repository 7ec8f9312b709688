// `roadcalib info` run as a user runs it: the figures it prints and how it fails.
#include <gtest/gtest.h>

#include <string>

#include "tests/app/run_roadcalib.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

using test::CommandResult;
using test::RunRoadcalib;

void ExpectContains(const CommandResult& result, const std::string& text) {
  EXPECT_NE(result.output.find(text), std::string::npos)
      << "output lacks '" << text << "':\n"
      << result.output;
}

TEST(InfoCommand, Drive0002PrintsFramesPathAndGroundTruth) {
  const CommandResult result = RunRoadcalib("info " + test::KittiRawDrive("0002").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  ExpectContains(result, "format         kitti-raw");
  ExpectContains(result, "10 stereo frames (numbers 0 to 9), 10 scans");
  // between the first and last image's exposure, the OXTS velocity integrated (8.02 from its GPS)
  ExpectContains(result, "path length    8.01");
  ExpectContains(result, "baseline 0.5372 m");
  ExpectContains(result, "1242x375 px");
  // T_cam_lidar = R_rect_00 * [R|T]_velo_to_cam, first row.
  ExpectContains(result, "[  0.0002348  -0.9999442  -0.0105635  -0.0027968]");
  ExpectContains(result, "reading scans: 10/10");
}

TEST(InfoCommand, Drive0009WithRearCrop) {
  const CommandResult result =
      RunRoadcalib("info " + test::KittiRawDrive("0009").string() + " --lidar-azimuth 90:270");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  ExpectContains(result, "51 stereo frames (numbers 0 to 50), 51 scans");
  ExpectContains(result, "azimuth crop 90:270 deg");
  ExpectContains(result, "poses          447 samples");
}

TEST(InfoCommand, FrameRangeAndRightCamera) {
  const CommandResult result =
      RunRoadcalib("info " + test::KittiRawDrive("0002").string() + " --frames 3:6 --camera 1");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  ExpectContains(result, "3 stereo frames (numbers 3 to 5), 10 scans");
  ExpectContains(result, "partner cam0 on the left");
}

TEST(InfoCommand, BadInputExitsWithStatusTwoAndNamesTheProblem) {
  CommandResult result = RunRoadcalib("info /no/such/drive");
  EXPECT_EQ(result.exit_code, 2);
  ExpectContains(result, "roadcalib: error: /no/such/drive: drive folder does not exist");

  result = RunRoadcalib("info " + test::KittiRawDrive("0002").string() + " --lidar-azimuth rear");
  EXPECT_EQ(result.exit_code, 2);
  ExpectContains(result, "azimuth range 'rear'");

  result = RunRoadcalib("info " + test::KittiRawDrive("0002").string() + " --format kitti-odometry");
  EXPECT_EQ(result.exit_code, 2);
  ExpectContains(result, "calib.txt");

  result = RunRoadcalib("info");  // a missing argument is bad input too
  EXPECT_EQ(result.exit_code, 2);
  ExpectContains(result, "DRIVE");
}

}  // namespace
}  // namespace roadcalib
