// `roadcalib qa` run as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/app/run_roadcalib.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

using test::RunRoadcalib;

TEST(QaCommand, WritesTheIndexForTheGroundTruthByDefault) {
  const auto out = test::ScratchDir("qa_command") / "qa";
  const auto result = RunRoadcalib("qa " + test::KittiRawDrive("0002").string() +
                                   " --frames 0:1 --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("1 frames rendered under ground truth"), std::string::npos)
      << result.output;
  EXPECT_TRUE(std::filesystem::exists(out / "index.html"));
  EXPECT_TRUE(std::filesystem::exists(out / "frame_000000_blend.jpg"));
}

TEST(QaCommand, TakesAnExtrinsicFromAFile) {
  const auto dir = test::ScratchDir("qa_command_extrinsic");
  std::ofstream(dir / "extrinsic.yaml")
      << "T_cam_vehicle: {xyz_m: [-0.31, 0.72, -1.09], rpy_deg: [7.0, -89.5, 83.2]}\n";
  const auto result = RunRoadcalib("qa " + test::KittiRawDrive("0002").string() +
                                   " --frames 0:1 --extrinsic " + (dir / "extrinsic.yaml").string() +
                                   " --out " + (dir / "qa").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("extrinsic.yaml"), std::string::npos) << result.output;
}

// With --compare, a second extrinsic beside the first; with a calibration.json, its own images
// (here frames 3 and 7) rather than a spread; a --compare file that is missing is named.
TEST(QaCommand, ComparesTwoExtrinsicsOnACalibrationsImages) {
  const auto dir = test::ScratchDir("qa_command_compare");
  std::ofstream(dir / "calibration.json")
      << R"({"T_cam_vehicle": {"xyz_m": [-0.27, 0.72, -1.09], "rpy_deg": [7.0, -89.5, 83.2]}, "frames": [3, 7]})";
  std::ofstream(dir / "other.yaml")
      << "T_cam_vehicle: {xyz_m: [-0.31, 0.72, -1.09], rpy_deg: [7.0, -89.5, 83.6]}\n";
  const std::string drive = test::KittiRawDrive("0002").string();
  auto result = RunRoadcalib("qa " + drive + " --extrinsic " + (dir / "calibration.json").string() +
                             " --compare " + (dir / "other.yaml").string() + " --out " + (dir / "qa").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("2 frames rendered under A ("), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("and B (from " + (dir / "other.yaml").string()), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("qa: frame 3:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("qa: frame 7:"), std::string::npos) << result.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "qa" / "frame_000003_compare_blend.jpg"));

  result = RunRoadcalib("qa " + drive + " --frames 0:1 --compare " + (dir / "absent.yaml").string() +
                        " --out " + (dir / "qa_absent").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("absent.yaml"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "qa_absent"));
}

// The map of a --config file's `map:` block, as calibrate builds it: with the moving-object filter
// off there, nothing is removed; --keep-moving-objects is not needed. A bad file is named, and
// nothing is written.
TEST(QaCommand, BuildsTheMapOfAConfigFile) {
  const auto dir = test::ScratchDir("qa_command_config");
  std::ofstream(dir / "keep.yaml") << "map:\n  remove_moving_objects: false\n";
  const std::string drive = test::KittiRawDrive("0002").string();
  auto result = RunRoadcalib("qa " + drive + " --frames 0:1 --config " + (dir / "keep.yaml").string() +
                             " --out " + (dir / "qa").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("qa: 0 points of moving objects removed"), std::string::npos)
      << result.output;
  result = RunRoadcalib("qa " + drive + " --frames 0:1 --out " + (dir / "qa_default").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(result.output.find("qa: 0 points of moving objects removed"), std::string::npos)
      << result.output;

  std::ofstream(dir / "bad.yaml") << "map:\n  disc_radius_factor: -1\n";
  result = RunRoadcalib("qa " + drive + " --frames 0:1 --config " + (dir / "bad.yaml").string() +
                        " --out " + (dir / "qa_bad").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("bad.yaml"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("disc_radius_factor"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "qa_bad"));
}

TEST(QaCommand, BadExtrinsicFileExitsWithStatusTwo) {
  const auto dir = test::ScratchDir("qa_command_bad");
  std::ofstream(dir / "extrinsic.yaml") << "T_cam_vehicle: {xyz_m: [1, 2]}\n";
  auto result = RunRoadcalib("qa " + test::KittiRawDrive("0002").string() + " --extrinsic " +
                             (dir / "extrinsic.yaml").string() + " --out " + (dir / "qa").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("field 'T_cam_vehicle'"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "qa"));

  result = RunRoadcalib("qa " + test::KittiRawDrive("0002").string() + " --extrinsic " +
                        (dir / "missing.yaml").string() + " --out " + (dir / "qa").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("missing.yaml: file is missing"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace roadcalib
