// `roadcalib simulate` run as a user runs it: what it says it wrote, and how a bad scene file
// fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/app/run_roadcalib.h"
#include "tests/render/sim/sim_test_drive.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

using test::CommandResult;
using test::RunRoadcalib;

TEST(SimulateCommand, WritesADriveAndSaysWhat) {
  const std::filesystem::path out = test::ScratchDir("sim_command") / "drive";
  const CommandResult result =
      RunRoadcalib("simulate --scene " + sim::test::SceneFile("curved_junction").string() +
                   " --out " + out.string() + " --seed 5 --duration 0.5 --image-scale 0.25");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("wrote drive    " + out.string()), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("5 stereo pairs of 320x140 px"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("rendering images"), std::string::npos) << result.output;
  EXPECT_TRUE(std::filesystem::exists(out / "drive.yaml"));
  EXPECT_TRUE(std::filesystem::exists(out / ".roadcalib-output"));  // the output rule's marker
  // A second run into the same folder is refused: it holds a drive.
  const CommandResult again =
      RunRoadcalib("simulate --scene " + sim::test::SceneFile("curved_junction").string() +
                   " --out " + out.string() + " --duration 0.5 --image-scale 0.25");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.output.find(out.string() + ": holds a drive (drive.yaml"), std::string::npos)
      << again.output;
  // With --overwrite it replaces the drive: a shorter one leaves none of the longer one's files.
  const CommandResult shorter =
      RunRoadcalib("simulate --scene " + sim::test::SceneFile("curved_junction").string() +
                   " --out " + out.string() + " --duration 0.3 --image-scale 0.25 --overwrite");
  ASSERT_EQ(shorter.exit_code, 0) << shorter.output;
  EXPECT_NE(shorter.output.find("3 stereo pairs"), std::string::npos) << shorter.output;
  EXPECT_TRUE(std::filesystem::exists(out / "images" / "cam_left" / "000002.png"));
  EXPECT_FALSE(std::filesystem::exists(out / "images" / "cam_left" / "000004.png"));
}

std::string ReadFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(SimulateCommand, IsAsHardAsARealDriveUnlessToldIdeal) {
  const std::filesystem::path dir = test::ScratchDir("sim_command_ideal");
  const std::string scene = " --scene " + sim::test::SceneFile("straight_crosswalk").string() +
                            " --duration 0.3 --image-scale 0.1";
  const CommandResult real = RunRoadcalib("simulate" + scene + " --out " + (dir / "real").string());
  ASSERT_EQ(real.exit_code, 0) << real.output;
  EXPECT_NE(real.output.find("traffic        4 moving cars"), std::string::npos) << real.output;
  EXPECT_NE(real.output.find("odometry       wander 0.012 m and 0.02 deg, drift 0 "),
            std::string::npos)
      << real.output;
  const std::string real_record = ReadFile(dir / "real" / "simulation.yaml");
  EXPECT_NE(real_record.find("traffic: 4 cars"), std::string::npos) << real_record;
  EXPECT_NE(real_record.find("vignetting: 0.3"), std::string::npos) << real_record;

  const CommandResult ideal =
      RunRoadcalib("simulate" + scene + " --ideal --out " + (dir / "ideal").string());
  ASSERT_EQ(ideal.exit_code, 0) << ideal.output;
  EXPECT_NE(ideal.output.find("traffic        0 moving cars"), std::string::npos) << ideal.output;
  EXPECT_NE(ideal.output.find("odometry       exact"), std::string::npos) << ideal.output;
  EXPECT_NE(ReadFile(dir / "ideal" / "simulation.yaml").find("odometry_noise: none"),
            std::string::npos);

  // A LiDAR odometry drifts; an unknown model is refused before anything is written.
  const CommandResult drifting = RunRoadcalib("simulate" + scene + " --ideal --odometry lidar-odometry --out " +
                                              (dir / "drifting").string());
  ASSERT_EQ(drifting.exit_code, 0) << drifting.output;
  EXPECT_NE(drifting.output.find("drift 0.005 of the distance"), std::string::npos)
      << drifting.output;
  const CommandResult unknown =
      RunRoadcalib("simulate" + scene + " --odometry gps --out " + (dir / "unknown").string());
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("--odometry"), std::string::npos) << unknown.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "unknown"));
}

TEST(SimulateCommand, BadSceneFileNamesTheField) {
  const std::filesystem::path dir = test::ScratchDir("sim_command_bad");
  {
    std::ofstream scene(dir / "bad.yaml");
    scene << "name: bad\nroad:\n  centerline:\n    - straight_m: 100\n  sidewalk_width_m: wide\n";
  }
  const CommandResult result = RunRoadcalib("simulate --scene " + (dir / "bad.yaml").string() +
                                            " --out " + (dir / "drive").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("bad.yaml: field 'road.sidewalk_width_m': expected a number"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "drive"));
  const CommandResult missing =
      RunRoadcalib("simulate --scene /no/such.yaml --out " + (dir / "drive").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("/no/such.yaml: scene file is missing"), std::string::npos)
      << missing.output;
}

}  // namespace
}  // namespace roadcalib
