// The whole calibration on small simulated drives.
#include "calib/calibrator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>

#include "calib/calibration_json.h"
#include "calib/optim/extrinsic_perturbation.h"
#include "calib/optim/parabola_fit.h"
#include "render/common/angles.h"
#include "tests/render/sim/sim_test_drive.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

CalibrationOptions FastOptions() {
  CalibrationOptions options;
  options.sweep.steps_per_side = 3;
  return options;
}

// A search that stays where it starts: one evaluation per level, no restarts, no plane or
// lateral stage, no fit along the road; only the probe along the road and the cost curves can
// move it.
CalibrationOptions StalledSearchOptions() {
  CalibrationOptions options = FastOptions();
  options.plane_first = false;
  options.lateral_grid = false;
  options.along_road_fit = false;
  options.max_restarts = 0;
  for (PyramidLevel& level : options.schedule) level.max_evaluations = 1;
  return options;
}

// The stalled search with no cost curves, and a probe that restarts from any lower sample.
CalibrationOptions StalledProbeOptions() {
  CalibrationOptions options = StalledSearchOptions();
  options.sweep.enabled = false;
  options.along_road_probe_drop = 0.0;
  return options;
}

// The stalled search with no cost curves and no probe, and a fit along the road for which every
// curve is flat: its significant rise is larger than any.
CalibrationOptions StalledFitOptions() {
  CalibrationOptions options = StalledSearchOptions();
  options.sweep.enabled = false;
  options.along_road_probe = false;
  options.along_road_fit = true;
  options.sweep.rise = 1e6;
  return options;
}

// The truth moved x_m along the vehicle's x.
Eigen::Isometry3d AlongRoadFromTheTruth(const Drive& drive, double x_m) {
  return PerturbExtrinsic(*drive.ground_truth_T_cam_vehicle,
                          (Vector6d() << x_m, 0, 0, 0, 0, 0).finished());
}

bool IsProbeSample(const TraceEntry& entry) { return entry.level == kAlongRoadProbeLevel; }
bool IsFitSample(const TraceEntry& entry) { return entry.level == kAlongRoadFitLevel; }

// The probe's entries of a result's trace, in order: f_sum at the optimum, then the samples.
std::vector<TraceEntry> ProbeSamples(const CalibrationResult& result) {
  std::vector<TraceEntry> samples;
  std::copy_if(result.trace.begin(), result.trace.end(), std::back_inserter(samples),
               IsProbeSample);
  return samples;
}

const TraceEntry& LowestOf(const std::vector<TraceEntry>& entries) {
  const auto by_total = [](const TraceEntry& a, const TraceEntry& b) { return a.total < b.total; };
  return *std::min_element(entries.begin(), entries.end(), by_total);
}

TEST(Calibrator, StartedAtTheTruthItStaysNearIt) {
  // The costs' minimum over the whole pipeline (selection, map, road, splat renders) lies near
  // the truth: started there, the optimiser moves by little. This short half-resolution drive is
  // checked loosely; the accuracy target is measured on the full-resolution default drive
  // (`roadcalib experiment accuracy`, README).
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  const CalibrationResult result =
      Calibrate(drive, *drive.ground_truth_T_cam_vehicle, FastOptions());
  ASSERT_NE(result.status, CalibrationResult::Status::kFailed) << result.message;
  const ExtrinsicError error = ErrorAgainst(*drive.ground_truth_T_cam_vehicle, result.T_cam_vehicle);
  EXPECT_LT(error.translation_m, 0.1);
  EXPECT_LT(error.rotation_rad * kRadToDeg, 1.0);
  EXPECT_EQ(result.frames.size(), 5u);
  EXPECT_GT(result.road_points, 10000u);
  // The search lowered f_sum, at the simplex's optimum where the fit along the road then moved x
  // to a vertex above it (this drive's curve along x rises 0.35 over the fit's range).
  const double searched =
      result.along_road_fit.moved
          ? std::min(result.final_costs.total, result.along_road_fit.optimum_total)
          : result.final_costs.total;
  EXPECT_LE(searched, result.initial_costs.total);
  // The cost curves: one per axis, lowest near the optimum, except along the road (x), which
  // only dash ends, stop lines and the crosswalk's edges constrain: on this short drive its
  // curve can fall far from the optimum (0.3 m ahead with the simulator's earlier floating
  // markings; not measured since), the weakest axis (see the README's limitations).
  ASSERT_EQ(result.sweeps.size(), 6u);
  for (const CostSweep& sweep : result.sweeps) {
    ASSERT_EQ(sweep.offsets.size(), 7u);
    EXPECT_EQ(sweep.names.size(), 4u);  // edge, NID, plane, geometry
    if (sweep.axis == 0) continue;
    const auto lowest = std::min_element(sweep.total.begin(), sweep.total.end());
    EXPECT_LE(std::abs(sweep.offsets[static_cast<std::size_t>(lowest - sweep.total.begin())]),
              sweep.axis < 3 ? 0.1 : 1.0 / kRadToDeg)
        << "axis " << sweep.axis;
  }
}

TEST(Calibrator, FromASeededOffsetItLowersTheCostAndTheRotationError) {
  // A loose bound from 0.27 m and 2 degrees off on this short half-resolution drive: the cost
  // falls and the rotation error shrinks; translations stay within the start's range. (The
  // accuracy target is measured on the full-resolution default drive: see the README.)
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  const Vector6d offset = RandomOffset(0.3, 3.0 / kRadToDeg, 11);
  const Eigen::Isometry3d start = PerturbExtrinsic(*drive.ground_truth_T_cam_vehicle, offset);
  CalibrationOptions options = FastOptions();
  options.sweep.enabled = false;
  std::vector<TraceEntry> seen;
  CalibrationCallbacks callbacks;
  callbacks.evaluation = [&](const TraceEntry& entry, const CostBreakdown&) { seen.push_back(entry); };
  const CalibrationResult result = Calibrate(drive, start, options, callbacks);
  ASSERT_NE(result.status, CalibrationResult::Status::kFailed) << result.message;
  const ExtrinsicError before = ErrorAgainst(*drive.ground_truth_T_cam_vehicle, start);
  const ExtrinsicError after = ErrorAgainst(*drive.ground_truth_T_cam_vehicle, result.T_cam_vehicle);
  EXPECT_LT(result.final_costs.total, result.initial_costs.total);
  EXPECT_LT(after.rotation_rad, before.rotation_rad);
  EXPECT_LT(after.translation_m, 0.5);
  // Each chosen image's alignment in pixels, measured with the start and with the result: the
  // LiDAR's edges closer to the camera's on the whole.
  ASSERT_EQ(result.alignment.size(), result.frames.size());
  double initial_px = 0.0, final_px = 0.0;
  for (std::size_t k = 0; k < result.alignment.size(); ++k) {
    const ImageAlignment& a = result.alignment[k];
    EXPECT_EQ(a.frame, result.frames[k]);
    EXPECT_TRUE(a.initial.Measured());
    EXPECT_TRUE(a.final.Measured());
    initial_px += a.initial.median_px;
    final_px += a.final.median_px;
  }
  EXPECT_LT(final_px, 0.7 * initial_px) << "initial " << initial_px << " px, final " << final_px << " px (summed)";
  // Every evaluation went through the callback and into the trace: the pyramid down to the
  // finest level, the fit along the road after it, and the probe along the road (or before a
  // search again from it).
  EXPECT_EQ(seen.size(), result.trace.size());
  EXPECT_EQ(static_cast<int>(seen.size()), result.evaluations);
  EXPECT_TRUE(std::any_of(result.trace.begin(), result.trace.end(), IsProbeSample));
  EXPECT_EQ(std::count_if(result.trace.begin(), result.trace.end(), IsFitSample) %
                (2 * options.along_road_fit_steps_per_side + 1),
            0);
  EXPECT_TRUE(result.along_road_fit.done);
  const auto last_search = std::find_if(result.trace.rbegin(), result.trace.rend(),
                                        [](const TraceEntry& e) { return e.level >= 0; });
  ASSERT_NE(last_search, result.trace.rend());
  EXPECT_EQ(last_search->level, static_cast<int>(options.schedule.size()) - 1);
  // The fit follows the final level.
  const auto first_fit = std::find_if(result.trace.begin(), result.trace.end(), IsFitSample);
  ASSERT_NE(first_fit, result.trace.begin());
  EXPECT_EQ(std::prev(first_fit)->level, static_cast<int>(options.schedule.size()) - 1);
}

TEST(Calibrator, TheFitAlongTheRoadMovesXToTheVertexOfItsParabola) {
  // Nelder-Mead given one evaluation per level stays at a start 8 cm ahead along the road. The
  // fit samples f_sum along x over +-0.2 m around it, and where the parabola through the samples
  // rises by less than the significant rise (made larger than any here) x moves to the
  // parabola's vertex: nearer the truth.
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  CalibrationOptions options = StalledFitOptions();
  const CalibrationProblem problem(drive, options);
  const Eigen::Isometry3d start = AlongRoadFromTheTruth(drive, 0.08);

  const CalibrationResult fitted = Calibrate(problem, start, options);
  ASSERT_NE(fitted.status, CalibrationResult::Status::kFailed) << fitted.message;
  ASSERT_TRUE(fitted.along_road_fit.moved) << fitted.termination;
  // The last window's samples: 2n + 1 of them, every 1/n of the range from its middle.
  std::vector<TraceEntry> samples;
  std::copy_if(fitted.trace.begin(), fitted.trace.end(), std::back_inserter(samples), IsFitSample);
  const int n = options.along_road_fit_steps_per_side;
  const double range = options.along_road_fit_range_m;
  ASSERT_EQ(samples.size(), static_cast<std::size_t>((2 * n + 1) * fitted.along_road_fit.windows));
  const std::vector<TraceEntry> last(samples.end() - (2 * n + 1), samples.end());
  const double middle = last[static_cast<std::size_t>(n)].delta[0];
  std::vector<double> offsets, totals;
  for (const TraceEntry& entry : last) {
    offsets.push_back((entry.delta[0] - middle) / range);
    totals.push_back(entry.total);
  }
  EXPECT_NEAR(offsets.front(), -1.0, 1e-9);
  EXPECT_NEAR(offsets.back(), 1.0, 1e-9);
  const Parabola parabola = FitParabola(offsets, totals);
  EXPECT_LE(std::abs(parabola.Vertex()), 0.5);  // within the window's central half
  EXPECT_NEAR(fitted.delta[0], middle + parabola.Vertex() * range, 1e-9);
  EXPECT_DOUBLE_EQ(fitted.along_road_fit.shift_m, fitted.delta[0]);
  EXPECT_NEAR(fitted.along_road_fit.rise, parabola.a, 1e-9);
  EXPECT_EQ(fitted.delta.tail<5>(), Vector6d::Zero().tail<5>());  // only x moves
  EXPECT_NE(fitted.termination.find("to the vertex of f_sum along the road"), std::string::npos)
      << fitted.termination;
  EXPECT_LT(std::abs(fitted.delta[0] + 0.08), 0.04);  // the truth is 8 cm behind the start

  // Where the parabola rises by more than the significant rise (here, where it rises at all),
  // the simplex's optimum stays.
  options.sweep.rise = 1e-6;
  const CalibrationResult kept = Calibrate(problem, start, options);
  EXPECT_TRUE(kept.along_road_fit.done);
  EXPECT_FALSE(kept.along_road_fit.moved);
  EXPECT_EQ(kept.along_road_fit.windows, 1);
  EXPECT_EQ(kept.delta, Vector6d::Zero());
  EXPECT_EQ(kept.termination.find("vertex"), std::string::npos) << kept.termination;
}

TEST(Calibrator, AFitWindowWithOneSideOfTheBowlIsCentredAgainOnItsVertex) {
  // Stalled 0.15 m ahead, the first window (-0.05 to +0.35 m from the truth) holds little of the
  // bowl beyond its bottom, and its vertex lies beyond the window's central half: the next window
  // is centred on it, and so on until a vertex lies in the central half.
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  CalibrationOptions options = StalledFitOptions();
  const CalibrationProblem problem(drive, options);
  const CalibrationResult fitted = Calibrate(problem, AlongRoadFromTheTruth(drive, 0.15), options);
  ASSERT_NE(fitted.status, CalibrationResult::Status::kFailed) << fitted.message;
  EXPECT_TRUE(fitted.along_road_fit.moved) << fitted.termination;
  EXPECT_GE(fitted.along_road_fit.windows, 2);
  const double error = std::abs(fitted.delta[0] + 0.15);
  EXPECT_LT(error, 0.05);

  // With one window, a vertex beyond its central half moves nothing.
  options.along_road_fit_windows = 1;
  const CalibrationResult one = Calibrate(problem, AlongRoadFromTheTruth(drive, 0.15), options);
  EXPECT_TRUE(one.along_road_fit.done);
  EXPECT_FALSE(one.along_road_fit.moved);
  EXPECT_EQ(one.delta, Vector6d::Zero());
}

TEST(Calibrator, ACostCurveSampleBelowTheOptimumRestartsTheSearchFromIt) {
  // Nelder-Mead given one evaluation per level stays at a start 2 degrees off in yaw. The cost
  // curve of yaw then has its lowest sample at the truth, 2 degrees back: the final level starts
  // again from there and the result keeps it. Without the restart, the result stays off.
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  CalibrationOptions options = StalledSearchOptions();
  options.sweep.range_rad = 3.0 / kRadToDeg;  // samples every degree
  options.along_road_probe = false;
  const CalibrationProblem problem(drive, options);
  const Eigen::Isometry3d start = PerturbExtrinsic(
      *drive.ground_truth_T_cam_vehicle, (Vector6d() << 0, 0, 0, 0, 0, 2.0 / kRadToDeg).finished());

  const CalibrationResult restarted = Calibrate(problem, start, options);
  ASSERT_NE(restarted.status, CalibrationResult::Status::kFailed) << restarted.message;
  const ExtrinsicError error = ErrorAgainst(*drive.ground_truth_T_cam_vehicle, restarted.T_cam_vehicle);
  EXPECT_LT(error.rotation_rad * kRadToDeg, 0.2);
  EXPECT_NE(restarted.termination.find("restarted from a cost-curve sample"), std::string::npos)
      << restarted.termination;
  EXPECT_LT(restarted.final_costs.total, restarted.initial_costs.total);
  ASSERT_EQ(restarted.sweeps.size(), 6u);  // swept again around the new optimum
  const CostSweep& yaw = restarted.sweeps[5];
  const auto lowest = std::min_element(yaw.total.begin(), yaw.total.end());
  EXPECT_EQ(yaw.offsets[static_cast<std::size_t>(lowest - yaw.total.begin())], 0.0);

  // Without the restart the lowest pose found is still the result: the yaw curve's lowest sample
  // itself, the start turned back by whole degrees, without a search from it.
  options.sweep.max_reoptimisations = 0;
  const CalibrationResult moved = Calibrate(problem, start, options);
  EXPECT_NE(moved.termination.find("moved to a cost-curve sample lower than the optimum"),
            std::string::npos)
      << moved.termination;
  EXPECT_EQ(moved.termination.find("restarted from a cost-curve sample"), std::string::npos);
  const double turned_deg = moved.delta[5] * kRadToDeg;
  EXPECT_NEAR(turned_deg, std::round(turned_deg), 1e-6);  // a sample, every degree
  EXPECT_LE(turned_deg, -1.0);
  EXPECT_LE(moved.final_costs.total, restarted.final_costs.total + 1.0);
}

TEST(Calibrator, ACostCurveSampleBeyondTheSearchBoundsDoesNotRestartTheSearch) {
  // As above, but the search may turn only 0.5 degree from the start and not move: every
  // sample, among them the yaw curve's lowest (the truth, 2 degrees back), lies beyond the
  // bounds. They are drawn, but the search does not start again from one (NLopt refuses a start
  // outside the bounds: the paper's forms, whose optimum lies on a bound, ended `calibrate`
  // with that error).
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  CalibrationOptions options = StalledSearchOptions();
  options.sweep.range_rad = 3.0 / kRadToDeg;
  options.along_road_probe = false;
  const Vector6d bound =
      (Vector6d() << 0, 0, 0, 0.5 / kRadToDeg, 0.5 / kRadToDeg, 0.5 / kRadToDeg).finished();
  options.minimizer.lower = -bound;
  options.minimizer.upper = bound;
  const CalibrationProblem problem(drive, options);
  const Eigen::Isometry3d start = PerturbExtrinsic(
      *drive.ground_truth_T_cam_vehicle, (Vector6d() << 0, 0, 0, 0, 0, 2.0 / kRadToDeg).finished());

  const CalibrationResult result = Calibrate(problem, start, options);
  ASSERT_NE(result.status, CalibrationResult::Status::kFailed) << result.message;
  EXPECT_EQ(result.termination.find("cost-curve sample"), std::string::npos) << result.termination;
  ASSERT_EQ(result.sweeps.size(), 6u);
  const CostSweep& yaw = result.sweeps[5];
  const auto lowest = std::min_element(yaw.total.begin(), yaw.total.end());
  EXPECT_LT(yaw.offsets[static_cast<std::size_t>(lowest - yaw.total.begin())], -1.5 / kRadToDeg);
  EXPECT_GT(ErrorAgainst(*drive.ground_truth_T_cam_vehicle, result.T_cam_vehicle).rotation_rad *
                kRadToDeg,
            1.5);
}

TEST(Calibrator, TheProbeAlongTheRoadRestartsTheSearchFromItsLowestSample) {
  // Nelder-Mead given one evaluation per level stays at a start 0.5 m ahead along the road. The
  // probe samples x every 5 cm over the bounds (+-0.6 m), the rest held; the pyramid starts again
  // from the lowest sample (and, given one evaluation per level, stays there), and the result
  // keeps it: nearer the truth than the start, at a lower cost than without the probe. A sample
  // must be lower by along_road_probe_drop: one that is not restarts nothing. (This short
  // drive's x is weak, its curve flat to within 1 in f_sum over the 0.6 m behind the start: the
  // lowest sample is 0.15 m from the truth. The probe's accuracy is measured on the default
  // drive, README.)
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  CalibrationOptions options = StalledProbeOptions();
  const CalibrationProblem problem(drive, options);
  const Eigen::Isometry3d start = AlongRoadFromTheTruth(drive, 0.5);

  const CalibrationResult probed = Calibrate(problem, start, options);
  ASSERT_NE(probed.status, CalibrationResult::Status::kFailed) << probed.message;
  EXPECT_NE(probed.termination.find("restarted from a lower cost along the road"), std::string::npos)
      << probed.termination;
  const std::vector<TraceEntry> samples = ProbeSamples(probed);
  ASSERT_EQ(samples.size(), 25u);  // the optimum and 24 samples
  const TraceEntry& lowest = LowestOf(samples);
  EXPECT_NE(lowest.delta[0], 0.0);
  EXPECT_NEAR(probed.delta[0], lowest.delta[0], 1e-12);
  EXPECT_LT(ErrorAgainst(*drive.ground_truth_T_cam_vehicle, probed.T_cam_vehicle).translation_m, 0.3);

  options.along_road_probe_drop = samples.front().total - lowest.total + 0.01;
  const CalibrationResult not_low_enough = Calibrate(problem, start, options);
  EXPECT_EQ(not_low_enough.termination.find("restarted"), std::string::npos)
      << not_low_enough.termination;
  EXPECT_EQ(not_low_enough.delta, Vector6d::Zero());

  options.along_road_probe = false;
  const CalibrationResult kept = Calibrate(problem, start, options);
  EXPECT_GT(ErrorAgainst(*drive.ground_truth_T_cam_vehicle, kept.T_cam_vehicle).translation_m, 0.45);
  EXPECT_LT(probed.final_costs.total, kept.final_costs.total);
}

TEST(Calibrator, TheSearchAgainFromTheProbeIsKeptOnlyWhenLowerByTheDrop) {
  // Started 0.4 m behind on this short drive, the probe's lowest sample lies further below the
  // optimum than the search again from it, given one evaluation per level, ends lower by the
  // final level's costs (the test asserts this premise first). With a drop between the two the search runs again (its levels follow
  // the probe in the trace) and the first optimum stays: a gain within the flatness along x is
  // not taken (on KITTI 0009 such a restart took x to the search bound, README).
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  CalibrationOptions options = StalledProbeOptions();
  // The premise is set up with the paper's three costs; the geometry term's own fall along x
  // from this start (about the same as the probe's) leaves it to chance.
  options.costs.use_geometry = false;
  const CalibrationProblem problem(drive, options);
  const Eigen::Isometry3d start = AlongRoadFromTheTruth(drive, -0.4);

  const CalibrationResult probed = Calibrate(problem, start, options);
  ASSERT_NE(probed.status, CalibrationResult::Status::kFailed) << probed.message;
  const std::vector<TraceEntry> samples = ProbeSamples(probed);
  ASSERT_FALSE(samples.empty());
  const double sample_gain = samples.front().total - LowestOf(samples).total;
  options.along_road_probe = false;
  const CalibrationResult unprobed = Calibrate(problem, start, options);
  const double search_gain = unprobed.final_costs.total - probed.final_costs.total;
  ASSERT_GT(search_gain, 0.0);
  ASSERT_GT(sample_gain, search_gain);

  options.along_road_probe = true;
  options.along_road_probe_drop = 0.5 * (sample_gain + search_gain);
  const CalibrationResult small_gain = Calibrate(problem, start, options);
  EXPECT_EQ(small_gain.termination.find("restarted"), std::string::npos) << small_gain.termination;
  // The result says that the search ran and what it gained.
  char gain[32];
  std::snprintf(gain, sizeof(gain), "%.2f lower", search_gain);
  EXPECT_NE(small_gain.termination.find("along the road ended " + std::string(gain) +
                                        ", not more than"),
            std::string::npos)
      << small_gain.termination;
  EXPECT_EQ(small_gain.delta, Vector6d::Zero());
  EXPECT_DOUBLE_EQ(small_gain.final_costs.total, unprobed.final_costs.total);
  const auto last_sample =
      std::find_if(small_gain.trace.rbegin(), small_gain.trace.rend(), IsProbeSample);
  ASSERT_NE(last_sample, small_gain.trace.rend());
  ASSERT_NE(last_sample, small_gain.trace.rbegin());
  EXPECT_EQ(std::prev(last_sample)->level, 0);
}

TEST(Calibrator, ADriveTooShortToMapTheRoadAheadFailsWithAReason) {
  const Drive& drive = sim::test::StraightTestDrive().drive;  // 2.5 s, 25 m
  const CalibrationResult result = Calibrate(drive, drive.initial_T_cam_vehicle, FastOptions());
  EXPECT_EQ(result.status, CalibrationResult::Status::kFailed);
  EXPECT_NE(result.message.find("too short"), std::string::npos) << result.message;
  EXPECT_FALSE(result.IsUsable());
}

TEST(CalibrationJson, HoldsTheTransformsCostsAndErrorAgainstTheTruth) {
  CalibrationResult result;
  result.status = CalibrationResult::Status::kConverged;
  Vector6d v;
  v << 0.1, 1.6, -1.7, -1.5, 0.01, -1.57;
  const Eigen::Isometry3d truth = FromXyzRpy(v);
  result.T_cam_vehicle = PerturbExtrinsic(truth, (Vector6d() << 0.01, 0, 0, 0, 0, 0.001).finished());
  result.initial_T_cam_vehicle = truth;
  CalibrationRecord record;
  record.ground_truth_T_cam_vehicle = truth;
  record.T_vehicle_lidar = {{"lidar_left", Eigen::Isometry3d::Identity()}};
  const nlohmann::json json = CalibrationToJson(result, record);
  EXPECT_EQ(json["status"], "converged");
  EXPECT_EQ(json["T_cam_vehicle"]["matrix"].size(), 16u);
  EXPECT_TRUE(json["T_cam_lidar"].contains("lidar_left"));
  EXPECT_NEAR(json["error"]["translation_m"].get<double>(), 0.01, 1e-9);
  EXPECT_NEAR(json["error"]["rotation_deg"].get<double>(), 0.001 * kRadToDeg, 1e-6);
  EXPECT_NEAR(json["error"]["per_axis"]["yaw_deg"].get<double>(), 0.001 * kRadToDeg, 1e-6);
}

TEST(CalibrationJson, KeepsEachImagesAlignment) {
  CalibrationResult result;
  result.status = CalibrationResult::Status::kConverged;
  ImageAlignment a;
  a.frame = 12;
  a.initial = PaintDistance{9.5, 4000, 900, false};
  a.final = PaintDistance{50.0, 300, 900, true};
  result.alignment = {a};
  CalibrationRecord record;
  record.T_vehicle_lidar = {{"lidar", Eigen::Isometry3d::Identity()}};
  const nlohmann::json json = CalibrationToJson(result, record);
  ASSERT_EQ(json["image_alignment"].size(), 1u);
  EXPECT_EQ(json["image_alignment"][0]["frame"], 12);
  const std::filesystem::path file = test::ScratchDir("alignment_json") / "calibration.json";
  WriteJsonFile(json, file);
  const CalibrationResult read = ReadCalibrationJson(file).result;
  ASSERT_EQ(read.alignment.size(), 1u);
  EXPECT_EQ(read.alignment[0].frame, 12);
  EXPECT_DOUBLE_EQ(read.alignment[0].initial.median_px, 9.5);
  EXPECT_EQ(read.alignment[0].initial.lidar_paint_pixels, 4000u);
  EXPECT_EQ(read.alignment[0].initial.camera_paint_pixels, 900u);
  EXPECT_FALSE(read.alignment[0].initial.clipped);
  EXPECT_TRUE(read.alignment[0].final.clipped);
}


// The result never costs more than the initial guess by the calibration's own cost: a fit along
// the road that moves x by whatever its parabola says (every curve counts as flat here) from
// the truth or near it either lowers f_sum or is undone, the initial guess kept and said so.
TEST(Calibrator, TheResultNeverCostsMoreThanTheInitialGuess) {
  const Drive& drive = sim::test::CalibrationTestDrive().drive;
  const CalibrationOptions options = StalledFitOptions();
  const CalibrationProblem problem(drive, options);
  int kept = 0;
  for (const double offset_m : {0.0, 0.02, -0.03}) {
    const Eigen::Isometry3d start = AlongRoadFromTheTruth(drive, offset_m);
    const CalibrationResult result = Calibrate(problem, start, options);
    ASSERT_NE(result.status, CalibrationResult::Status::kFailed) << result.message;
    EXPECT_LE(result.final_costs.total, result.initial_costs.total) << "offset " << offset_m;
    if (result.termination.find("the initial guess is kept") != std::string::npos) {
      ++kept;
      EXPECT_TRUE(result.T_cam_vehicle.isApprox(start)) << "offset " << offset_m;
      EXPECT_EQ(result.status, CalibrationResult::Status::kNotConverged);
      EXPECT_DOUBLE_EQ(result.final_costs.total, result.initial_costs.total);
    }
  }
  RecordProperty("initial_guess_kept", kept);
}

}  // namespace
}  // namespace roadcalib
