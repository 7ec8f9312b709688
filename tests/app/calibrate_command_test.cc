// `roadcalib calibrate` run as a user runs it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "calib/io/key_value_file.h"
#include "calib/optim/extrinsic_perturbation.h"
#include "render/common/angles.h"
#include "tests/app/run_roadcalib.h"
#include "tests/render/sim/sim_test_drive.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

using test::RunRoadcalib;

nlohmann::json ReadJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

TEST(CalibrateCommand, ADriveWhereCalibrationCannotWorkSaysSoAndExitsThree) {
  const auto& drive = sim::test::StraightTestDrive();  // too short to map the road ahead
  const auto out = test::ScratchDir("calibrate_command_short");
  const auto result =
      RunRoadcalib("calibrate " + drive.result.folder.string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 3) << result.output;
  EXPECT_NE(result.output.find("calibration    FAILED: the drive is too short"), std::string::npos)
      << result.output;
  const nlohmann::json json = ReadJson(out / "calibration.json");
  EXPECT_EQ(json["status"], "failed");
  EXPECT_NE(json["message"].get<std::string>().find("too short"), std::string::npos);
}

TEST(CalibrateCommand, AConfigurationCanLowerThePathAheadThatTheMapNeeds) {
  // With a LiDAR that sees ahead (KITTI's whole scan), the road an image sees is scanned at once;
  // the 30 m of driving that a rear-looking LiDAR needs after the image do not apply. The other
  // settings (the search's, the ray caster for every render) reach the calibration too.
  const auto& drive = sim::test::StraightTestDrive();
  const auto scratch = test::ScratchDir("calibrate_command_path_ahead");
  const auto out = scratch / "out";  // the options file beside it: --out is roadcalib's alone
  std::ofstream(scratch / "config.yaml")
      << "map: {min_path_ahead_m: 0}\n"
         "optimizer: {max_evaluations_per_level: 5, translation_bound_m: 1.2,\n"
         "            rotation_bound_deg: 9, along_road_probe: false, significant_rise: 40,\n"
         "            along_road_fit: false}\n"
         "render: {ray_cast: true, visibility_oversampling: 1.25}\n"
         "costs: {preset: paper, plane_form: absolute}\n";
  const auto result = RunRoadcalib("calibrate " + drive.result.folder.string() + " --out " +
                                   out.string() + " --no-sweep --config " +
                                   (scratch / "config.yaml").string());
  EXPECT_EQ(result.output.find("too short"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("optimising, level 3 of 3"), std::string::npos) << result.output;
  const nlohmann::json json = ReadJson(out / "calibration.json");
  EXPECT_EQ(json["selected_images"].size(), 5u);
  // The other settings reached the search, as the result's record of its options says.
  const nlohmann::json& optimizer = json["configuration"]["optimizer"];
  EXPECT_DOUBLE_EQ(optimizer["upper"][0].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(optimizer["lower"][2].get<double>(), -1.2);
  EXPECT_NEAR(optimizer["upper"][5].get<double>(), 9.0 * M_PI / 180.0, 1e-12);
  EXPECT_FALSE(optimizer["along_road_probe"].get<bool>());
  EXPECT_FALSE(optimizer["along_road_fit"].get<bool>());
  EXPECT_FALSE(json["optimisation"].contains("along_road_fit"));  // no fit ran
  EXPECT_DOUBLE_EQ(optimizer["along_road_probe_drop"].get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(json["configuration"]["sweep"]["rise"].get<double>(), 40.0);
  EXPECT_TRUE(json["configuration"]["render"]["ray_cast"].get<bool>());
  EXPECT_DOUBLE_EQ(json["configuration"]["render"]["visibility_oversampling"].get<double>(), 1.25);
  // The preset first, then the single fields that refine it.
  const nlohmann::json& costs = json["configuration"]["costs"];
  EXPECT_DOUBLE_EQ(costs["k_nid"].get<double>(), 500.0);
  EXPECT_EQ(costs["edges"], "canny");
  EXPECT_FALSE(costs["edge_normalise"].get<bool>());
  EXPECT_EQ(costs["plane_form"], "absolute");
}

TEST(CalibrateCommand, CalibratesASimulatedDriveAndWritesTheResult) {
  const auto& drive = sim::test::CalibrationTestDrive();
  const auto out = test::ScratchDir("calibrate_command_sim");
  const auto result = RunRoadcalib("calibrate " + drive.result.folder.string() + " --out " +
                                   out.string() + " --init-perturb 0.1,3 --seed 4 --no-sweep --no-checks");
  ASSERT_TRUE(result.exit_code == 0 || result.exit_code == 3) << result.output;
  EXPECT_NE(result.output.find("optimising, level 3 of 3"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("error          "), std::string::npos) << result.output;
  // Without the cost curves the uncertainty is not measured, and says so instead of 0.0000.
  EXPECT_NE(result.output.find("uncertainty    not measured"), std::string::npos) << result.output;
  const nlohmann::json json = ReadJson(out / "calibration.json");
  EXPECT_EQ(json["T_vehicle_cam"]["xyz_m"].size(), 3u);
  EXPECT_TRUE(json["T_cam_lidar"].contains("lidar_left"));
  EXPECT_TRUE(json["T_cam_lidar"].contains("lidar_right"));
  EXPECT_EQ(json["selected_images"].size(), 5u);
  EXPECT_TRUE(json["error"].contains("translation_m"));
  EXPECT_TRUE(json["error"].contains("per_axis"));
  EXPECT_NE(json["initial_guess"]["source"].get<std::string>().find("seed 4"), std::string::npos);
  // The start the experiments draw for seed 4 within 0.1 m and 3 deg, to the last bit (3 deg is
  // one of the angles where dividing by 180/pi and multiplying by pi/180 differ), so a run of an
  // experiment repeats as this command.
  const Eigen::Isometry3d start = PerturbExtrinsic(*drive.drive.ground_truth_T_cam_vehicle,
                                                   RandomOffset(0.1, 3.0 * kDegToRad, 4));
  const nlohmann::json& matrix = json["initial_guess"]["T_cam_vehicle"]["matrix"];
  for (int i = 0; i < 16; ++i) {
    EXPECT_EQ(matrix[i].get<double>(), start.matrix()(i / 4, i % 4)) << "element " << i;
  }
  EXPECT_LT(json["costs"]["final"]["total"].get<double>(), json["costs"]["initial"]["total"].get<double>());
  // The ready-to-paste forms beside it, of the same estimate: KITTI's Tr is T_cam_lidar.
  EXPECT_EQ(json["frame_names"]["camera"], "cam_left_optical_frame");
  // Where it comes from: the command as typed, the libraries, the commit.
  const std::string command_line = json["provenance"]["command_line"];
  EXPECT_NE(command_line.find("calibrate " + drive.result.folder.string()), std::string::npos)
      << command_line;
  EXPECT_NE(json["provenance"]["dependencies"].get<std::string>().find("Embree 3"), std::string::npos);
  EXPECT_FALSE(json["provenance"]["commit"].get<std::string>().empty());
  // The drive's files it read, hashed: every image of the pair, every scan, the trajectory.
  EXPECT_EQ(json["provenance"]["inputs"]["sha256"].get<std::string>().size(), 64u);
  EXPECT_GT(json["provenance"]["inputs"]["files"].get<int>(), 10);
  const KeyValueFile kitti = KeyValueFile::Read(out / "extrinsic_kitti.txt");
  const Eigen::MatrixXd Tr = kitti.Matrix("Tr_lidar_left", 3, 4);
  const nlohmann::json& T_cam_lidar = json["T_cam_lidar"]["lidar_left"]["matrix"];
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(Tr(i / 4, i % 4), T_cam_lidar[i].get<double>(), 1e-9) << i;
  for (const char* file : {"extrinsic.txt", "extrinsic_ros.txt", "extrinsic_urdf.xml",
                           "extrinsic_autoware.yaml"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out / file)) << file;
  }
}

// A short search (few evaluations, no probe or fit along the road) so that the checks' five
// calibrations take seconds: what is tested is that they run and are reported, not accuracy.
std::filesystem::path ShortSearchConfig(const std::filesystem::path& scratch, const std::string& checks) {
  const auto file = scratch / "short_search.yaml";
  std::ofstream(file) << "optimizer: {max_evaluations_per_level: 25, along_road_probe: false,\n"
                         "            along_road_fit: false}\n"
                         "checks: " << checks << "\n";
  return file;
}

TEST(CalibrateCommand, RunsItsSelfChecksAndJudgesWithoutTheGroundTruth) {
  const auto& drive = sim::test::CalibrationTestDrive();
  const auto scratch = test::ScratchDir("calibrate_command_checks");
  const auto config = ShortSearchConfig(scratch, "{starts: 2}");
  const auto result = RunRoadcalib("calibrate " + drive.result.folder.string() + " --out " +
                                   (scratch / "out").string() + " --init-perturb 0.05,0.5 --seed 2 " +
                                   "--no-report --config " + config.string());
  ASSERT_TRUE(result.exit_code == 0 || result.exit_code == 3) << result.output;
  for (const char* line : {"starts         ", "stereo check   cam_right ", "split check    frames",
                           "verdict        "}) {
    EXPECT_NE(result.output.find(line), std::string::npos) << line << "\n" << result.output;
  }
  // Progress names the check that is running.
  EXPECT_NE(result.output.find("check, start 2 of 2: optimising"), std::string::npos);
  EXPECT_NE(result.output.find("check, cam_right: "), std::string::npos);
  EXPECT_NE(result.output.find("check, second half: "), std::string::npos);
  const nlohmann::json json = ReadJson(scratch / "out" / "calibration.json");
  const nlohmann::json& checks = json["self_checks"];
  ASSERT_TRUE(checks["repeatability"]["run"].get<bool>()) << checks.dump(1);
  ASSERT_EQ(checks["repeatability"]["starts"].size(), 2u);
  int kept = 0;
  for (const nlohmann::json& start : checks["repeatability"]["starts"]) kept += start["kept"].get<bool>();
  EXPECT_EQ(kept, 1);
  // The second start is the initial guess moved within the default 0.1 m and 1 deg.
  const nlohmann::json& offset = checks["repeatability"]["starts"][1]["start_offset"];
  for (int k = 0; k < 6; ++k) {
    EXPECT_LE(std::abs(offset[k].get<double>()), k < 3 ? 0.1 : 1.0 * kDegToRad);
  }
  EXPECT_GT(std::abs(offset[0].get<double>()), 0.0);
  ASSERT_TRUE(checks["stereo"]["run"].get<bool>()) << checks.dump(1);
  EXPECT_EQ(checks["stereo"]["second"], "cam_right");
  EXPECT_GE(checks["stereo"]["mismatch_m"].get<double>(), 0.0);
  ASSERT_TRUE(checks["split"]["run"].get<bool>()) << checks.dump(1);
  EXPECT_NE(checks["split"]["first"], checks["split"]["second"]);
  // Every check in the verdict, the three self-checks measured; none reads the ground truth.
  const nlohmann::json& verdict = json["verdict"];
  ASSERT_EQ(verdict["checks"].size(), 9u);
  for (const nlohmann::json& check : verdict["checks"]) {
    const std::string name = check["name"];
    if (name == "repeatability" || name == "stereo" || name == "split") {
      EXPECT_NE(check["state"], "not run") << check.dump();
    }
    EXPECT_EQ(check["detail"].get<std::string>().find("ground truth"), std::string::npos);
  }
  EXPECT_TRUE(json["error"].contains("translation_m"));  // reported beside the verdict
}

TEST(CalibrateCommand, ChecksBeyondTheTimeBudgetDoNotRunAndTheVerdictIsNotUsable) {
  const auto& drive = sim::test::CalibrationTestDrive();
  const auto scratch = test::ScratchDir("calibrate_command_budget");
  const auto config = ShortSearchConfig(scratch, "{time_budget_s: 0}");
  const auto result = RunRoadcalib("calibrate " + drive.result.folder.string() + " --out " +
                                   (scratch / "out").string() + " --init-perturb 0.05,0.5 " +
                                   "--no-report --no-sweep --config " + config.string());
  ASSERT_TRUE(result.exit_code == 0 || result.exit_code == 3) << result.output;
  const nlohmann::json json = ReadJson(scratch / "out" / "calibration.json");
  for (const char* name : {"repeatability", "stereo", "split"}) {
    EXPECT_FALSE(json["self_checks"][name]["run"].get<bool>()) << name;
    EXPECT_NE(json["self_checks"][name]["not_run"].get<std::string>().find("time budget"),
              std::string::npos)
        << name;
  }
  EXPECT_NE(json["verdict"]["level"], "usable");
  EXPECT_NE(result.output.find("not run: "), std::string::npos) << result.output;
}

TEST(CalibrateCommand, BadArgumentsExitWithStatusTwo) {
  const auto out = test::ScratchDir("calibrate_command_bad");
  // Values of the wrong length or range, each named (none reaches the drive).
  const auto expect_argument_error = [&out](const std::string& arguments, const std::string& message) {
    const auto bad = RunRoadcalib("calibrate " + test::KittiRawDrive("0002").string() + " --out " +
                                  out.string() + " " + arguments);
    EXPECT_EQ(bad.exit_code, 2) << arguments;
    EXPECT_NE(bad.output.find(message), std::string::npos) << bad.output;
  };
  expect_argument_error("--init-perturb 0.3", "--init-perturb '0.3' is not T_M,R_DEG");
  expect_argument_error("--init-perturb 1,2,3", "--init-perturb '1,2,3' is not T_M,R_DEG");
  expect_argument_error("--init-perturb 1e9,3", "is not T_M,R_DEG");
  expect_argument_error("--init-perturb 0.1,1 --seed -1",
                        "--seed: expected a whole number, 0 or more, not '-1'");
  expect_argument_error("--images 0", "--images: expected a whole number, 1 or more, not '0'");
  expect_argument_error("--lidar-azimuth nan:10", "azimuth range 'nan:10' must have MIN != MAX");
  // A configuration with a bad value: exit status 2 and a message naming the field.
  const auto expect_config_error = [&](const std::string& yaml, const std::string& message) {
    std::ofstream(out / "config.yaml") << yaml;
    expect_argument_error("--config " + (out / "config.yaml").string(), message);
  };
  expect_config_error("costs: {preset: mine}\n", "field 'costs.preset': expected default or paper");
  expect_config_error("costs: {edges: sobel}\n", "field 'costs.edges': expected gradient, canny or paint");
  expect_config_error("costs: {plane_form: signed}\n",
                      "field 'costs.plane_form': expected huber, absolute or signed_sum");
  expect_config_error("optimizer: {restarts_from_cost_curves: -1}\n",
                      "field 'optimizer.restarts_from_cost_curves': expected a whole number, 0 or more");
  expect_config_error("optimizer: {max_evaluations_per_level: 0}\n",
                      "field 'optimizer.max_evaluations_per_level': expected a whole number, 1 or more");
  expect_config_error("optimizer: {significant_rise: -1}\n",
                      "field 'optimizer.significant_rise': expected a number above 0");
  expect_config_error("optimizer: {translation_bound_m: 0}\n",
                      "field 'optimizer.translation_bound_m': expected a number above 0 and at most 10 m");
  // Bounds no drive needs: a typo, not a search over kilometres.
  expect_config_error("optimizer: {translation_bound_m: 1e9}\n",
                      "field 'optimizer.translation_bound_m': expected a number above 0 and at most 10 m");
  expect_config_error("optimizer: {rotation_bound_deg: 360}\n",
                      "field 'optimizer.rotation_bound_deg': expected a number above 0 and at most 90 deg");
  expect_config_error("checks: {starts: 1000000}\n",
                      "field 'checks.starts': expected a whole number from 1 to 100");
  expect_config_error("checks: {start_offset_m: 50}\n",
                      "field 'checks.start_offset_m': expected a number from 0 to 10 m");
  expect_config_error("map: {min_path_ahead_m: 1e12}\n",
                      "field 'map.min_path_ahead_m': expected a number from 0 to 1000 m");
  expect_config_error("images: 2.5\n", "field 'images': expected a whole number, 1 or more");
  expect_config_error("checks: {starts: 0}\n", "field 'checks.starts': expected a whole number, 1 or more");
  expect_config_error("checks: {time_budget_s: -1}\n",
                      "field 'checks.time_budget_s': expected a number of 0 or more");
  expect_config_error("map: {keep_marking_relief: maybe}\n",
                      "field 'map.keep_marking_relief': expected true or false");
  expect_config_error("map: {min_path_ahead_m: -5}\n",
                      "field 'map.min_path_ahead_m': expected a number from 0 to 1000 m");
  expect_config_error("costs: {edge_border_px: 1.5}\n",
                      "field 'costs.edge_border_px': expected a whole number, 0 or more");
  expect_config_error("render: {blend: often}\n", "field 'render.blend': expected true or false");
  expect_config_error("render: {visibility_oversampling: 3}\n",
                      "field 'render.visibility_oversampling': expected a number from 1 to 2");
  // A misspelt key is an error, not a setting silently left at its default.
  expect_config_error("render: {blnd: true}\n",
                      "unknown field 'render.blnd' (expected one of: blend, ray_cast, "
                      "visibility_oversampling)");
  expect_config_error("image: 3\n", "unknown field 'image'");
  // Weights: none so large that it alone is the sum, and something left to minimise.
  expect_config_error("costs: {k_nid: 1e308}\n",
                      "field 'costs.k_nid': expected a weight from 0 to 1e6");
  expect_config_error("costs: {k_edge: 0, k_nid: 0, k_plane: 0, use_geometry: false}\n",
                      "every cost term is off or weighted 0: there is nothing to minimise");
  // A section or key given twice is an error, not the first silently kept.
  expect_config_error("costs: {k_nid: 10}\ncosts: {k_edge: 3}\n", "field 'costs' is given twice");
  expect_config_error("costs: {k_nid: 10, k_nid: 20}\n", "field 'costs.k_nid' is given twice");
}

}  // namespace
}  // namespace roadcalib
