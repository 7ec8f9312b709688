// Smoke tests of the experiments at their quick size on the shared 6 s simulated drive: each
// writes its page, plots and CSV, with the rows expected and finite numbers. What the numbers
// say is the full size's business (docs/experiments.md), not a test's.
#include <gtest/gtest.h>

#include <map>

#include <algorithm>
#include <cmath>
#include <functional>

#include "calib/io/input_error.h"
#include "calib/io/kitti_raw.h"
#include "calib/io/native_drive.h"
#include "experiments/workbench/experiment.h"
#include "experiments/workbench/merge_runs.h"
#include "experiments/workbench/workbench.h"
#include "tests/experiments/experiment_outputs.h"
#include "tests/render/sim/sim_test_drive.h"
#include "tests/test_support.h"

namespace roadcalib::experiments {
namespace {

using test::Csv;
using test::NumbersAreFinite;
using test::PageShowsOutputs;
using test::ReadCsv;
using test::ReadText;

const std::vector<std::string> kRunNumbers = {
    "offset_x_m", "offset_yaw_deg", "initial_translation_error_m", "initial_rotation_error_deg",
    "translation_error_m", "rotation_error_deg", "error_x_m", "error_y_m", "error_z_m",
    "error_roll_deg", "error_pitch_deg", "error_yaw_deg", "evaluations", "final_cost", "seconds"};
const std::vector<std::string> kSummaryNumbers = {
    "runs", "success_rate", "translation_error_median_m", "translation_error_max_m",
    "rotation_error_median_deg", "rotation_error_max_deg", "mean_seconds"};

ExperimentOutput RunQuick(const std::string& name, const std::string& folder,
                          const Drive* partner = nullptr,
                          std::function<void(CalibrationOptions*)> tune_options = {},
                          const std::string& tune_options_source = "",
                          const std::vector<int>& variants = {}) {
  const ExperimentInfo* info = FindExperiment(name);
  EXPECT_NE(info, nullptr) << name;
  ExperimentInput input;
  input.drive = &sim::test::CalibrationTestDrive().drive;
  input.partner_drive = partner;
  input.size = ExperimentSize::kQuick;
  input.out = roadcalib::test::ScratchDir(folder);
  input.tune_options = std::move(tune_options);
  input.tune_options_source = tune_options_source;
  input.variants = variants;
  return info->run(input);
}

// Errors are distances: >= 0, and a success rate lies in [0, 1].
void ExpectSaneRuns(const ExperimentOutput& output, std::size_t runs, std::size_t groups) {
  ASSERT_EQ(output.csv.size(), 2u);
  const Csv csv = ReadCsv(output.csv[0]);
  EXPECT_EQ(csv.rows.size(), runs);
  EXPECT_TRUE(NumbersAreFinite(csv, kRunNumbers));
  for (const auto& row : csv.rows) {
    EXPECT_GE(std::stod(row[csv.Column("translation_error_m")]), 0.0);
    EXPECT_GE(std::stod(row[csv.Column("rotation_error_deg")]), 0.0);
    EXPECT_GT(std::stoi(row[csv.Column("evaluations")]), 0);
  }
  const Csv summary = ReadCsv(output.csv[1]);
  EXPECT_EQ(summary.rows.size(), groups);
  EXPECT_TRUE(NumbersAreFinite(summary, kSummaryNumbers));
  const std::string page = ReadText(output.html);
  for (const auto& row : summary.rows) {
    const double rate = std::stod(row[summary.Column("success_rate")]);
    EXPECT_GE(rate, 0.0);
    EXPECT_LE(rate, 1.0);
    // The page's table says the same as the CSV, as successes of runs.
    const int n = std::stoi(row[summary.Column("runs")]);
    const std::string cells = "<td>" + row[summary.Column("group")] + "</td><td>" +
                              std::to_string(static_cast<int>(std::lround(rate * n))) + "/" +
                              std::to_string(n) + "</td>";
    EXPECT_NE(page.find(cells), std::string::npos) << cells;
  }
  EXPECT_NE(page.find("<th>median error</th>"), std::string::npos);
  EXPECT_TRUE(PageShowsOutputs(output));
  EXPECT_GT(output.seconds, 0.0);
}

TEST(Experiments, EveryNameIsFoundAndUnknownOnesAreNot) {
  EXPECT_EQ(Experiments().size(), 13u);
  for (const ExperimentInfo& info : Experiments()) EXPECT_EQ(FindExperiment(info.name), &info);
  EXPECT_EQ(FindExperiment("no-such-experiment"), nullptr);
  EXPECT_THROW(ParseExperimentSize("medium"), std::invalid_argument);
}

TEST(Experiments, VariantNumbersAreListsOfNumbersAndRanges) {
  EXPECT_EQ(ParseVariantNumbers("3"), std::vector<int>({3}));
  EXPECT_EQ(ParseVariantNumbers("9,1-3,2"), std::vector<int>({1, 2, 3, 9}));
  EXPECT_EQ(ParseVariantNumbers("998-999"), std::vector<int>({998, 999}));
  // Numbers past the cap are refused before a range is expanded, huge or not.
  for (const char* bad : {"", "0", "2-1", "1,", ",1", "1,,2", "a", "1-", "-2", "+2", " 2", "1.5",
                          "1000", "1-2000000000", "99999999999"}) {
    EXPECT_THROW(ParseVariantNumbers(bad), std::invalid_argument) << "'" << bad << "'";
  }
}

TEST(Experiments, VariantsOutsideTheAblationOrOfAnotherExperimentAreRefusedNamingThem) {
  ExperimentInput input;
  input.size = ExperimentSize::kFull;
  input.variants = {1, 3};
  EXPECT_NO_THROW(CheckVariants(*FindExperiment("ablation-renderer"), input));
  input.variants = {1, 4};
  try {
    CheckVariants(*FindExperiment("ablation-renderer"), input);
    ADD_FAILURE() << "variant 4 of 3 was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what())
                  .find("ablation-renderer has 3 variants: 1 nearest-centre "
                        "splat (as configured), 2 blended splat, 3 ray cast"),
              std::string::npos)
        << error.what();
  }
  // The full size of the images ablation has 1..5 spaced, 5 unspaced and 5 random.
  EXPECT_EQ(FindExperiment("ablation-images")->variants(input).size(), 7u);
  input.variants = {1};
  EXPECT_THROW(CheckVariants(*FindExperiment("accuracy"), input), std::invalid_argument);
  EXPECT_FALSE(FindExperiment("accuracy")->variants);
}

TEST(Experiments, AccuracyQuick) {
  const ExperimentOutput output = RunQuick("accuracy", "experiment_accuracy");
  ASSERT_EQ(output.csv.size(), 2u);
  const Csv runs = ReadCsv(output.csv[0]);
  EXPECT_EQ(runs.rows.size(), 2u);
  EXPECT_TRUE(NumbersAreFinite(runs, kRunNumbers));
  const Csv summary = ReadCsv(output.csv[1]);
  ASSERT_EQ(summary.rows.size(), 1u);
  EXPECT_TRUE(NumbersAreFinite(summary, {"worst_translation_m", "worst_rotation_deg",
                                         "median_translation_m", "median_rotation_deg"}));
  // The worst run is no better than the median, and the verdict is one of the two words.
  EXPECT_GE(std::stod(summary.rows[0][summary.Column("worst_translation_m")]),
            std::stod(summary.rows[0][summary.Column("median_translation_m")]));
  const std::string met = summary.rows[0][summary.Column("target_met")];
  EXPECT_TRUE(met == "yes" || met == "no") << met;
  EXPECT_TRUE(PageShowsOutputs(output));
}

TEST(Experiments, RepeatabilityRunsInPartsThatMerge) {
  // 2 runs for each of 1 and 2 images, each number of images a part of its own.
  const ExperimentOutput two =
      RunQuick("repeatability", "experiment_repeatability_2", nullptr, {}, "", {2});
  ExpectSaneRuns(two, 2, 1);
  const std::string two_page = ReadText(two.html);
  EXPECT_NE(two_page.find("for k = 2 of the 2 informative images"), std::string::npos);
  EXPECT_NE(two_page.find("Only variant 2 of its 2 is run here"), std::string::npos);
  const ExperimentOutput one =
      RunQuick("repeatability", "experiment_repeatability_1", nullptr, {}, "", {1});
  ExpectSaneRuns(one, 2, 1);

  const auto out = roadcalib::test::ScratchDir("experiment_repeatability_merged");
  const ExperimentOutput merged = MergeRuns({one.html.parent_path(), two.html.parent_path()}, out);
  const Csv all = ReadCsv(out / "repeatability_runs.csv");
  ASSERT_EQ(all.rows.size(), 4u);
  const std::size_t group = all.Column("group");
  const std::size_t offset_x = all.Column("offset_x_m");
  EXPECT_EQ(all.rows[0][group], "1");
  EXPECT_EQ(all.rows[2][group], "2");
  // Both parts started their seeds from the same offsets.
  EXPECT_EQ(all.rows[0][offset_x], all.rows[2][offset_x]);
  EXPECT_EQ(all.rows[1][offset_x], all.rows[3][offset_x]);
  EXPECT_NE(all.rows[0][offset_x], all.rows[1][offset_x]);
  EXPECT_TRUE(PageShowsOutputs(merged));
  // The merged page names what its groups differ by as the parts' pages do.
  EXPECT_NE(ReadText(merged.html).find("error per number of images"), std::string::npos);
}

TEST(Experiments, RepeatabilityRefusesMoreImagesThanTheDriveOffers) {
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  const Drive one_frame = WithFrames(drive, {drive.frames[2].frame_index});
  ExperimentInput input;
  input.drive = &one_frame;
  input.out = roadcalib::test::ScratchDir("experiment_repeatability_too_many");
  input.variants = {2};
  try {
    FindExperiment("repeatability")->run(input);
    FAIL() << "ran 2 images of a drive with one";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("asks for 2 images, the drive offers 1"),
              std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(std::filesystem::exists(input.out / "repeatability_runs.csv"));
}

TEST(Experiments, SensitivityQuick) {
  const ExperimentOutput output = RunQuick("sensitivity", "experiment_sensitivity");
  ASSERT_EQ(output.csv.size(), 1u);
  const Csv csv = ReadCsv(output.csv[0]);
  // 2 selections x 2 image counts x 6 axes x (2 * 2 + 1) offsets.
  EXPECT_EQ(csv.rows.size(), 2u * 2 * 6 * 5);
  EXPECT_TRUE(NumbersAreFinite(csv, {"images", "offset", "edge", "nid", "plane", "f_sum"}));
  EXPECT_EQ(output.png.size(), 4u);
  EXPECT_TRUE(PageShowsOutputs(output));
}

TEST(Experiments, TunedOptionsReachEveryCalibration) {
  // The command's --config: with the edge term off, the sweeps show NID and plane only.
  const ExperimentOutput output =
      RunQuick("sensitivity", "experiment_sensitivity_tuned", nullptr,
               [](CalibrationOptions* options) { options->costs.use_edge = false; }, "edge_off.yaml");
  ASSERT_EQ(output.csv.size(), 1u);
  const Csv csv = ReadCsv(output.csv[0]);
  EXPECT_EQ(std::count(csv.header.begin(), csv.header.end(), "edge"), 0);
  EXPECT_TRUE(NumbersAreFinite(csv, {"nid", "plane", "f_sum"}));
  // The page says which options were used.
  EXPECT_NE(ReadText(output.html).find("tuned by edge_off.yaml"), std::string::npos);
}

TEST(Experiments, StereoQuick) {
  const auto& test_drive = sim::test::CalibrationTestDrive();
  DriveLoadOptions right;
  right.camera = 1;
  const Drive partner = LoadNativeDrive(test_drive.result.folder, right);
  const ExperimentOutput output = RunQuick("stereo", "experiment_stereo", &partner);
  ASSERT_EQ(output.csv.size(), 3u);
  const Csv table = ReadCsv(output.csv[0]);
  EXPECT_EQ(table.rows.size(), 5u);
  EXPECT_TRUE(NumbersAreFinite(table, {"x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"}));
  // The expected difference is the baseline: its length in the vehicle frame.
  const auto& expected = table.rows[3];
  const double baseline = std::hypot(std::stod(expected[1]), std::stod(expected[2]),
                                     std::stod(expected[3]));
  EXPECT_NEAR(baseline, test_drive.drive.stereo.BaselineM(), 1e-6);
  const Csv summary = ReadCsv(output.csv[1]);
  EXPECT_EQ(summary.rows.size(), 2u);
  EXPECT_TRUE(NumbersAreFinite(summary, {"evaluations", "final_cost", "seconds",
                                         "translation_error_vs_truth_m"}));
  const Csv relative = ReadCsv(output.csv[2]);
  ASSERT_EQ(relative.rows.size(), 1u);
  EXPECT_TRUE(NumbersAreFinite(relative, {"translation_error_m", "rotation_error_deg"}));
  EXPECT_GE(std::stod(relative.rows[0][0]), 0.0);
  EXPECT_TRUE(PageShowsOutputs(output));
}

TEST(Experiments, VerdictNeverCallsAResultFarOffUsableOnADriveBuiltToFail) {
  // The drive with its odometry 3 % too long (variant 2), calibrated with every self-check.
  const auto& test_drive = sim::test::CalibrationTestDrive();
  DriveLoadOptions right;
  right.camera = 1;
  const Drive partner = LoadNativeDrive(test_drive.result.folder, right);
  const ExperimentOutput output =
      RunQuick("verdict", "experiment_verdict", &partner, {}, "", {2});
  ASSERT_EQ(output.csv.size(), 2u);
  const Csv runs = ReadCsv(output.csv[0]);
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_TRUE(NumbersAreFinite(runs, {"translation_error_m", "rotation_error_deg", "seconds"}));
  for (const auto& row : runs.rows) {
    EXPECT_EQ(row[runs.Column("variant")], "odometry 3 % long");
    const double m = std::stod(row[runs.Column("translation_error_m")]);
    const double deg = std::stod(row[runs.Column("rotation_error_deg")]);
    // The rule: more than 5 cm or 0.3 deg off is never usable.
    if (m > 0.05 || deg > 0.3) EXPECT_NE(row[runs.Column("verdict")], "usable");
    EXPECT_EQ(row[runs.Column("class")], m > 0.05 || deg > 0.3 ? "off" : (m <= 0.02 && deg <= 0.1 ? "accurate" : "between"));
    // Every self-check ran: the verdict judged the run on all of them.
    EXPECT_EQ(row[runs.Column("not_run_checks")], "") << row[runs.Column("not_run_checks")];
  }
  const Csv summary = ReadCsv(output.csv[1]);
  ASSERT_EQ(summary.rows.size(), 1u);
  EXPECT_EQ(summary.rows[0][summary.Column("false_usable")], "0");
  EXPECT_TRUE(PageShowsOutputs(output));
}

TEST(Experiments, StereoWithoutThePartnerDriveIsRefused) {
  const Drive drive;
  ExperimentInput input;
  input.drive = &drive;
  input.out = roadcalib::test::ScratchDir("experiment_stereo_no_partner");
  EXPECT_THROW(FindExperiment("stereo")->run(input), std::invalid_argument);
}

TEST(Experiments, TravelOnDrive0009FindsTheCameraMovingAsTheOdometryAcrossTheRoad) {
  // Drive 0009's camera, followed by its own stereo motion, moves as the OXTS's velocity says at
  // KITTI's calibration: across the road within a tenth of a degree (median over the pairs).
  const Drive drive = LoadKittiRawDrive(roadcalib::test::KittiRawDrive("0009"), DriveLoadOptions{});
  ExperimentInput input;
  input.drive = &drive;
  input.size = ExperimentSize::kFull;
  input.out = roadcalib::test::ScratchDir("experiment_travel");
  const ExperimentOutput output = FindExperiment("travel")->run(input);
  ASSERT_EQ(output.csv.size(), 1u);
  const Csv pairs = ReadCsv(output.csv[0]);
  ASSERT_TRUE(NumbersAreFinite(pairs, {"right_deg", "down_deg", "angle_deg"}));
  std::vector<double> right;
  std::size_t refined = 0;
  for (const auto& row : pairs.rows) {
    if (row[pairs.Column("trajectory")] == "as loaded") {
      right.push_back(std::stod(row[pairs.Column("right_deg")]));
    } else {
      ++refined;
    }
  }
  ASSERT_GE(right.size(), 15u);
  EXPECT_EQ(refined, right.size());  // the same pairs with the refined trajectory
  std::sort(right.begin(), right.end());
  EXPECT_NEAR(right[right.size() / 2], 0.0, 0.1);
  EXPECT_TRUE(PageShowsOutputs(output));
}

TEST(Experiments, StereoDepthOnDrive0002AgreesWithTheLidarWithinAFewPerCent) {
  // Drive 0002's whole LiDAR sees what the camera sees: at KITTI's calibration the stereo depth
  // of the road and of what stands beside it lies within a few per cent of the scans'.
  const Drive drive = LoadKittiRawDrive(roadcalib::test::KittiRawDrive("0002"), DriveLoadOptions{});
  ExperimentInput input;
  input.drive = &drive;
  input.size = ExperimentSize::kFull;
  input.out = roadcalib::test::ScratchDir("experiment_stereo_depth");
  const ExperimentOutput output = FindExperiment("stereo-depth")->run(input);
  ASSERT_EQ(output.csv.size(), 3u);
  // Every frame's road plane, fitted to SGBM's disparity and refined on the intensities:
  // stereo's and the scan's within 5 cm and half a degree, and the two methods within 2 cm
  // (a median within 5 mm).
  const Csv planes = ReadCsv(output.csv[1]);
  EXPECT_EQ(planes.rows.size(), 2 * drive.frames.size());
  ASSERT_TRUE(NumbersAreFinite(planes, {"height_difference_m", "pitch_difference_deg"}));
  std::map<std::string, std::map<std::string, double>> heights;  // [frame][method]
  for (const auto& row : planes.rows) {
    EXPECT_LT(std::abs(std::stod(row[planes.Column("height_difference_m")])), 0.05);
    EXPECT_LT(std::abs(std::stod(row[planes.Column("pitch_difference_deg")])), 0.5);
    heights[row[planes.Column("frame")]][row[planes.Column("method")]] =
        std::stod(row[planes.Column("stereo_height_m")]);
  }
  std::vector<double> method_differences;
  for (const auto& [frame, by_method] : heights) {
    ASSERT_EQ(by_method.size(), 2u) << "frame " << frame;
    method_differences.push_back(by_method.at("photometric") - by_method.at("disparity"));
    EXPECT_LT(std::abs(method_differences.back()), 0.02) << "frame " << frame;
  }
  std::nth_element(method_differences.begin(),
                   method_differences.begin() + static_cast<long>(method_differences.size() / 2),
                   method_differences.end());
  EXPECT_LT(std::abs(method_differences[method_differences.size() / 2]), 0.005);
  // The road in each scan ahead of the LiDAR and behind it, and stereo's: all found, within a
  // degree of each other.
  const Csv slopes = ReadCsv(output.csv[2]);
  EXPECT_FALSE(slopes.rows.empty());
  ASSERT_TRUE(NumbersAreFinite(slopes, {"slope_ahead_deg", "slope_behind_deg", "difference_deg",
                                        "slope_stereo_deg", "stereo_minus_behind_deg"}));
  for (const auto& row : slopes.rows) {
    EXPECT_LT(std::abs(std::stod(row[slopes.Column("difference_deg")])), 1.0);
    EXPECT_LT(std::abs(std::stod(row[slopes.Column("stereo_minus_behind_deg")])), 1.0);
  }
  const Csv csv = ReadCsv(output.csv[0]);
  ASSERT_TRUE(NumbersAreFinite(csv, {"depth_m", "points", "median_residual_px",
                                     "median_residual_percent"}));
  int road = 0, other = 0;
  for (const auto& row : csv.rows) {
    const bool on_road = row[csv.Column("surface")] == "road";
    (on_road ? road : other) += 1;
    EXPECT_GT(std::stoi(row[csv.Column("points")]), 1000);
    EXPECT_LT(std::abs(std::stod(row[csv.Column("median_residual_percent")])), 3.0)
        << row[csv.Column("surface")] << " at " << row[csv.Column("depth_m")] << " m";
  }
  EXPECT_GE(road, 4);
  EXPECT_GE(other, 4);
  EXPECT_TRUE(PageShowsOutputs(output));
}

TEST(Experiments, StereoDepthOnARearOnlyDriveComparesStereosRoadWithTheRoadBehind) {
  // Drive 0013's scans hold only the rear half: no point lands in the image, and no road lies
  // ahead of the LiDAR, but stereo's road plane still meets the road behind within a degree.
  const Drive drive = LoadKittiRawDrive(roadcalib::test::KittiRawDrive("0013"), DriveLoadOptions{});
  ExperimentInput input;
  input.drive = &drive;
  input.out = roadcalib::test::ScratchDir("experiment_stereo_depth_rear");
  const ExperimentOutput output = FindExperiment("stereo-depth")->run(input);
  ASSERT_EQ(output.png.size(), 1u) << "a residual plot with no residual";
  EXPECT_EQ(output.png[0].filename(), "stereo_depth_road_slopes.png");
  const Csv slopes = ReadCsv(output.csv[2]);
  ASSERT_FALSE(slopes.rows.empty());
  ASSERT_TRUE(NumbersAreFinite(slopes, {"slope_behind_deg", "slope_stereo_deg", "stereo_minus_behind_deg"}));
  for (const auto& row : slopes.rows) {
    EXPECT_EQ(row[slopes.Column("slope_ahead_deg")], "") << "a road ahead of a rear-only scan";
    EXPECT_LT(std::abs(std::stod(row[slopes.Column("stereo_minus_behind_deg")])), 1.0);
  }
  EXPECT_TRUE(PageShowsOutputs(output));
}

TEST(Experiments, StereoDepthWithoutGroundTruthIsRefused) {
  const Drive drive;
  ExperimentInput input;
  input.drive = &drive;
  input.out = roadcalib::test::ScratchDir("experiment_stereo_depth_no_truth");
  EXPECT_THROW(FindExperiment("stereo-depth")->run(input), std::invalid_argument);
}

// Drive 0009's map from the rear half of its sweeps against the front half of each image's own
// scan: levelled on the road, the map's road lies where the LiDAR saw it at the image's instant,
// near the camera within a few centimetres in every image; with the odometry as it comes it
// lies several centimetres above.
std::map<std::string, std::vector<double>> RoadDifferences(const ExperimentOutput& output) {
  std::map<std::string, std::vector<double>> by_band;  // depth band -> each image's median
  const Csv road = ReadCsv(output.csv[2]);
  EXPECT_TRUE(NumbersAreFinite(road, {"points", "median_map_minus_scan_m"}));
  for (const auto& row : road.rows) {
    by_band[row[road.Column("depth_low_m")]].push_back(
        std::stod(row[road.Column("median_map_minus_scan_m")]));
  }
  return by_band;
}

TEST(Experiments, ScanOnMapShowsDrive0009sMapLevelledOnTheRoad) {
  DriveLoadOptions load;
  load.lidar_azimuth_deg = AzimuthRange::Parse("90:270");
  const Drive drive = LoadKittiRawDrive(roadcalib::test::KittiRawDrive("0009"), load);
  ExperimentInput input;
  input.drive = &drive;
  input.out = roadcalib::test::ScratchDir("experiment_scan_on_map");
  const ExperimentOutput levelled = FindExperiment("scan-on-map")->run(input);
  ASSERT_EQ(levelled.csv.size(), 3u);
  EXPECT_TRUE(PageShowsOutputs(levelled));
  const auto near = RoadDifferences(levelled);
  ASSERT_EQ(near.count("4"), 1u);
  ASSERT_EQ(near.count("8"), 1u);
  for (const std::string band : {"4", "8"}) {
    ASSERT_GE(near.at(band).size(), 2u);
    for (const double d : near.at(band)) EXPECT_LT(std::abs(d), 0.03) << "levelled, " << band << " m";
  }
  input.tune_options = [](CalibrationOptions* options) { options->map.levelling.enabled = false; };
  input.out = roadcalib::test::ScratchDir("experiment_scan_on_map_unlevelled");
  const auto as_it_comes = RoadDifferences(FindExperiment("scan-on-map")->run(input));
  double largest = 0.0;
  for (const auto& [band, values] : as_it_comes) {
    for (const double d : values) largest = std::max(largest, std::abs(d));
  }
  EXPECT_GT(largest, 0.05);
  // The scan's points on the map: the six-parameter optimum and its cost are numbers.
  const Csv optimum = ReadCsv(levelled.csv[0]);
  ASSERT_EQ(optimum.rows.size(), 2u);
  EXPECT_TRUE(NumbersAreFinite(optimum, {"cost_at_truth", "cost_at_optimum", "optimum_z_m"}));
  EXPECT_LE(std::stod(optimum.rows[0][optimum.Column("cost_at_optimum")]),
            std::stod(optimum.rows[0][optimum.Column("cost_at_truth")]));
}

TEST(Experiments, ScanOnMapRefusesADriveItsMapWouldHoldEntire) {
  const Drive drive = LoadKittiRawDrive(roadcalib::test::KittiRawDrive("0009"), DriveLoadOptions{});
  ExperimentInput input;
  input.drive = &drive;
  input.out = roadcalib::test::ScratchDir("experiment_scan_on_map_uncropped");
  EXPECT_THROW(FindExperiment("scan-on-map")->run(input), std::invalid_argument);
}

TEST(Experiments, CostAblationQuick) {
  // all, 4 alone, 3 pairs of the paper's, the paper's three, paper forms, 4 weights x 2; one run
  // each.
  ExpectSaneRuns(RunQuick("ablation-costs", "experiment_ablation_costs"), 18, 18);
}

TEST(Experiments, OptimiserAblationQuick) {
  ExpectSaneRuns(RunQuick("ablation-optimiser", "experiment_ablation_optimiser"), 4, 4);
}

TEST(Experiments, RendererAblationQuick) {
  // The splat as configured, the splat with the other intensity rule, the ray caster.
  ExpectSaneRuns(RunQuick("ablation-renderer", "experiment_ablation_renderer"), 3, 3);
}

TEST(Experiments, ImagesAblationQuick) {
  // 1 and 2 spaced, 2 unspaced, 2 random.
  ExpectSaneRuns(RunQuick("ablation-images", "experiment_ablation_images"), 4, 4);
}

TEST(Experiments, BasinQuick) {
  const ExperimentOutput output = RunQuick("basin", "experiment_basin");
  ExpectSaneRuns(output, 2, 2);
  // The offsets have the sizes asked for: 0.1 m and 0.5 m.
  const Csv runs = ReadCsv(output.csv[0]);
  EXPECT_NEAR(std::stod(runs.rows[0][runs.Column("initial_translation_error_m")]), 0.1, 1e-6);
  EXPECT_NEAR(std::stod(runs.rows[1][runs.Column("initial_translation_error_m")]), 0.5, 1e-6);
}

// Each offset size is a variant: run one at a time, the sizes merge back into one table, their
// runs from the same seeded directions.
TEST(Experiments, TheBasinRunsInPartsThatMerge) {
  const ExperimentOutput large = RunQuick("basin", "experiment_basin_large", nullptr, {}, "", {2});
  ExpectSaneRuns(large, 1, 1);
  const Csv runs = ReadCsv(large.csv[0]);
  EXPECT_EQ(runs.rows[0][runs.Column("group")], "0.5 m 5 deg");
  EXPECT_NEAR(std::stod(runs.rows[0][runs.Column("initial_translation_error_m")]), 0.5, 1e-6);
  EXPECT_NE(ReadText(large.html).find("Only variant 2 of its 2 is run here"), std::string::npos);

  const ExperimentOutput small = RunQuick("basin", "experiment_basin_small", nullptr, {}, "", {1});
  const auto out = roadcalib::test::ScratchDir("experiment_basin_merged");
  const ExperimentOutput merged =
      MergeRuns({small.html.parent_path(), large.html.parent_path()}, out);
  const Csv all = ReadCsv(out / "basin_runs.csv");
  ASSERT_EQ(all.rows.size(), 2u);
  EXPECT_EQ(all.rows[0][all.Column("group")], "0.1 m 1 deg");
  EXPECT_EQ(all.rows[1][all.Column("group")], "0.5 m 5 deg");
  // The merged page has the basin's success-rate curve, as the whole run's has.
  EXPECT_EQ(merged.png.size(), 3u);
  EXPECT_TRUE(std::filesystem::is_regular_file(out / "basin_success.png"));
  EXPECT_TRUE(PageShowsOutputs(merged));
}

TEST(Experiments, WithFramesKeepsOnlyThoseFrames) {
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  const std::vector<int> frames = {drive.frames[2].frame_index, drive.frames[5].frame_index};
  const Drive subset = WithFrames(drive, frames);
  ASSERT_EQ(subset.frames.size(), 2u);
  EXPECT_EQ(subset.frames[0].frame_index, frames[0]);
  EXPECT_EQ(subset.scans.size(), drive.scans.size());
  EXPECT_THROW(WithFrames(drive, {-5}), std::invalid_argument);
}

TEST(Experiments, OffsetsOfSizeHaveThatSize) {
  for (const Vector6d& offset : OffsetsOfSize(5, 0.4, 0.07, 3)) {
    EXPECT_NEAR(offset.head<3>().norm(), 0.4, 1e-12);
    EXPECT_NEAR(offset.tail<3>().norm(), 0.07, 1e-12);
  }
  const auto a = UniformOffsets(3, 0.3, 0.05, 1);
  EXPECT_EQ(a, UniformOffsets(3, 0.3, 0.05, 1));  // seeded: the same runs every time
  for (const Vector6d& offset : a) {
    EXPECT_LE(offset.head<3>().cwiseAbs().maxCoeff(), 0.3);
    EXPECT_LE(offset.tail<3>().cwiseAbs().maxCoeff(), 0.05);
  }
}

}  // namespace
}  // namespace roadcalib::experiments
