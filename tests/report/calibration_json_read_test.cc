// calibration.json written and read back: what the report needs survives the round trip.
#include "calib/calibration_json.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "calib/io/input_error.h"
#include "calib/verdict.h"
#include "render/geometry/rigid_transform.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

CalibrationResult SampleResult() {
  CalibrationResult result;
  result.status = CalibrationResult::Status::kConverged;
  result.message = "few road markings";
  result.initial_T_cam_vehicle = FromXyzRpy((Vector6d() << 0.1, 1.7, -1.5, 1.6, -1.5, 0.0).finished());
  result.delta << 0.01, -0.02, 0.03, 0.001, -0.002, 0.003;
  result.T_cam_vehicle = FromXyzRpy((Vector6d() << 0.25, 1.69, -1.71, 1.57, -1.52, 0.01).finished());
  for (int f = 0; f < 4; ++f) {
    ImageAnalysis a;
    a.frame_index = 10 + f;
    a.timestamp_s = 0.1 * f;
    a.utility = 100.0 * f;
    a.vanishing.voting_lines = 20 + f;
    a.vanishing.found = a.road_found = true;
    a.message = f == 0 ? "no plane" : "";
    result.selection.images.push_back(a);
  }
  result.selection.selected = {3, 1};
  result.frames = {13, 11};
  result.initial_costs = {3.0, {{"edge", 2.0, 1.0, 0}, {"nid", 0.9, 1.0, 1}}};
  result.final_costs = {2.0, {{"edge", 1.2, 1.0, 0}, {"nid", 0.8, 1.0, 0}}};
  result.evaluations = 3;
  result.marking_relief_m_per_intensity = 0.0021;
  result.termination = "converged";
  result.trace = {{0, 1, Vector6d::Zero(), 3.0}, {0, 2, Vector6d::Constant(0.01), 2.5},
                  {1, 3, result.delta, 2.0}};
  result.timings = {{"image selection", 1.5}, {"optimisation", 4.0}};
  result.along_road_fit = {true, true, 2, 8.0, 0.32, -0.012, 1.9};
  result.uncertainty << 0.1, 0.05, 0.02, 0.01, 0.008, 0.009;
  CostSweep sweep;
  sweep.axis = 4;
  sweep.offsets = {-0.05, 0.0, 0.05};
  sweep.total = {3.0, 2.0, 3.5};
  sweep.names = {"edge", "nid"};
  sweep.terms = {{1.5, 1.2, 1.6}, {0.9, 0.8, 0.95}};
  result.sweeps = {sweep};
  RepeatabilityCheck& starts = result.checks.repeatability;
  starts.run = true;
  starts.not_run = "2 of 3 starts ran";
  StartOutcome first, second;
  first.converged = first.kept = true;
  first.total = 2.0;
  second.start_offset << 0.05, -0.02, 0.01, 0.004, -0.003, 0.002;
  second.delta << 0.01, 0.0, 0.0, 0.0, 0.0, 0.001;
  second.total = 2.1;
  second.message = "the optimum lies on the search bounds";
  second.from_kept << 0.003, 0.0, -0.001, 0.0, 0.0001, 0.0;
  second.from_kept_m = 0.0032;
  starts.starts = {first, second};
  starts.converged = 1;
  starts.largest_m = 0.0032;
  result.checks.stereo.run = true;
  result.checks.stereo.converged = true;
  result.checks.stereo.first = "image_00";
  result.checks.stereo.second = "image_01";
  result.checks.stereo.mismatch << 0.01, 0.002, -0.003, 0.0001, 0.0002, -0.0003;
  result.checks.stereo.mismatch_m = 0.0106;
  result.checks.stereo.mismatch_deg = 0.021;
  result.checks.split.not_run = "turned off (--no-split-check)";
  return result;
}

TEST(CalibrationJsonRead, TheReportsInputsSurviveTheRoundTrip) {
  const CalibrationResult result = SampleResult();
  CalibrationRecord record;
  record.drive_name = "sample";
  record.drive_source = "/data/sample";
  record.format = "native";
  record.loader = {"kitti-raw", 2, "5:50", "90:270", "", 0.205, "velocity"};
  record.ground_truth_T_cam_vehicle = result.T_cam_vehicle;
  record.T_vehicle_lidar = {{"top", FromXyzRpy(Vector6d::Constant(0.2))}};
  record.frames = {"chassis", "front_cam"};
  record.provenance = {"roadcalib calibrate 'my drive' --out o", "abc123-dirty", "Embree 3.13.5",
                       "2026-12-25T01:02:03Z", "car-7, 2 cores", {std::string(64, 'e'), 13, 123456}};
  CalibrationOptions options;
  options.sweep.steps_per_side = 3;
  options.costs.k_nid = 42.0;
  options.schedule = {{0.5, 0.0, 77}};
  options.map.discs.keep_marking_relief = !options.map.discs.keep_marking_relief;
  options.splat.blend = !options.splat.blend;
  options.ray_cast = !options.ray_cast;
  options.visibility_oversampling = 1.75;
  options.selection.analysis.road.mask_fill_holes_fraction = 0.03;
  options.map.discs.radius_factor = 1.1;
  options.costs.edge.border_px = 3;
  options.costs.nid.smoothed_render = false;
  options.costs.edge.gap_close_px = 2;
  options.costs.edge.normalise = false;
  options.costs.edge.edges = EdgeAlignmentOptions::Edges::kCanny;
  options.costs.plane.form = PlaneFittingOptions::Form::kAbsolute;
  options.sweep.rise = 7.5;
  options.along_road_probe_drop = 6.5;
  options.along_road_fit = !options.along_road_fit;
  options.checks.starts = 5;
  options.checks.split = false;
  options.checks.time_budget_s = 123.0;
  options.along_road_fit_range_m = 0.15;
  options.along_road_fit_steps_per_side = 5;
  options.along_road_fit_windows = 4;
  record.options = options;
  record.config_file = "cfg.yaml";
  const std::filesystem::path file = test::ScratchDir("json_round_trip") / "calibration.json";
  WriteJsonFile(CalibrationToJson(result, record), file);

  // The verdict is in the file, as the report judges it.
  std::ifstream in(file);
  const nlohmann::json written = nlohmann::json::parse(in);
  const Verdict verdict = JudgeCalibration(result);
  EXPECT_EQ(written.at("verdict").at("level").get<std::string>(), ToString(verdict.level));
  ASSERT_EQ(written.at("verdict").at("checks").size(), verdict.checks.size());
  for (std::size_t k = 0; k < verdict.checks.size(); ++k) {
    const nlohmann::json& check = written.at("verdict").at("checks")[k];
    EXPECT_EQ(check.at("name").get<std::string>(), verdict.checks[k].name);
    EXPECT_EQ(check.at("state").get<std::string>(), ToString(verdict.checks[k].state));
    EXPECT_EQ(check.at("passed").get<bool>(), verdict.checks[k].state == VerdictCheck::State::kPassed);
  }
  EXPECT_EQ(written.at("verdict").at("reasons").get<std::vector<std::string>>(), verdict.reasons);
  EXPECT_EQ(written.at("verdict").at("next_step").get<std::string>(), verdict.next_step);

  const CalibrationFile back = ReadCalibrationJson(file);
  EXPECT_EQ(back.result.status, result.status);
  EXPECT_EQ(back.result.message, result.message);
  EXPECT_TRUE(test::PosesNear(back.result.T_cam_vehicle, result.T_cam_vehicle, 1e-9, 1e-9));
  EXPECT_TRUE(test::PosesNear(back.result.initial_T_cam_vehicle, result.initial_T_cam_vehicle, 1e-9, 1e-9));
  EXPECT_TRUE(back.result.delta.isApprox(result.delta, 1e-12));
  EXPECT_TRUE(back.result.uncertainty.isApprox(result.uncertainty, 1e-9));
  EXPECT_EQ(back.result.frames, result.frames);
  ASSERT_EQ(back.result.selection.images.size(), 4u);
  EXPECT_EQ(back.result.selection.selected, result.selection.selected);
  EXPECT_DOUBLE_EQ(back.result.selection.images[2].utility, 200.0);
  EXPECT_EQ(back.result.selection.images[0].message, "no plane");
  ASSERT_EQ(back.result.trace.size(), 3u);
  EXPECT_EQ(back.result.trace[2].level, 1);
  EXPECT_TRUE(back.result.trace[2].delta.isApprox(result.delta));
  ASSERT_EQ(back.result.sweeps.size(), 1u);
  EXPECT_EQ(back.result.sweeps[0].axis, 4);
  EXPECT_EQ(back.result.sweeps[0].names, result.sweeps[0].names);
  EXPECT_EQ(back.result.sweeps[0].terms, result.sweeps[0].terms);
  ASSERT_EQ(back.result.final_costs.terms.size(), 2u);
  EXPECT_EQ(back.result.final_costs.terms[0].name, "edge");  // the order survives
  EXPECT_EQ(back.result.initial_costs.terms[1].missing, 1);
  ASSERT_EQ(back.result.timings.size(), 2u);
  EXPECT_EQ(back.result.timings[0].stage, "image selection");
  EXPECT_EQ(back.record.drive_source, "/data/sample");
  EXPECT_EQ(back.record.frames.vehicle, "chassis");
  EXPECT_EQ(back.record.frames.camera, "front_cam");
  EXPECT_EQ(back.record.provenance.command_line, "roadcalib calibrate 'my drive' --out o");
  EXPECT_EQ(back.record.provenance.commit, "abc123-dirty");
  EXPECT_EQ(back.record.provenance.machine, "car-7, 2 cores");
  EXPECT_EQ(back.record.provenance.inputs.sha256, std::string(64, 'e'));
  EXPECT_EQ(back.record.provenance.inputs.files, 13u);
  EXPECT_EQ(back.record.provenance.inputs.bytes, 123456u);
  EXPECT_EQ(back.record.loader.format, "kitti-raw");
  EXPECT_EQ(back.record.loader.camera, 2);
  EXPECT_EQ(back.record.loader.frames, "5:50");
  EXPECT_EQ(back.record.loader.lidar_azimuth, "90:270");
  EXPECT_DOUBLE_EQ(back.record.loader.kitti_elevation_correction_deg, 0.205);
  EXPECT_EQ(back.record.loader.kitti_oxts_positions, "velocity");
  ASSERT_TRUE(back.record.ground_truth_T_cam_vehicle);
  ASSERT_EQ(back.record.T_vehicle_lidar.size(), 1u);
  EXPECT_EQ(back.options.sweep.steps_per_side, 3);
  EXPECT_DOUBLE_EQ(back.options.costs.k_nid, 42.0);
  ASSERT_EQ(back.options.schedule.size(), 1u);
  EXPECT_EQ(back.options.schedule[0].max_evaluations, 77);
  EXPECT_EQ(back.options.map.discs.keep_marking_relief, options.map.discs.keep_marking_relief);
  EXPECT_EQ(back.options.splat.blend, options.splat.blend);
  EXPECT_EQ(back.options.ray_cast, options.ray_cast);
  EXPECT_DOUBLE_EQ(back.options.visibility_oversampling, 1.75);
  EXPECT_DOUBLE_EQ(back.options.selection.analysis.road.mask_fill_holes_fraction, 0.03);
  EXPECT_DOUBLE_EQ(back.options.map.discs.radius_factor, 1.1);

  EXPECT_EQ(back.options.costs.edge.border_px, 3);
  EXPECT_FALSE(back.options.costs.nid.smoothed_render);
  EXPECT_EQ(back.options.costs.edge.gap_close_px, 2);
  EXPECT_FALSE(back.options.costs.edge.normalise);
  EXPECT_EQ(back.options.costs.edge.edges, EdgeAlignmentOptions::Edges::kCanny);
  EXPECT_EQ(back.options.costs.plane.form, PlaneFittingOptions::Form::kAbsolute);
  EXPECT_DOUBLE_EQ(back.options.sweep.rise, 7.5);
  EXPECT_DOUBLE_EQ(back.options.along_road_probe_drop, 6.5);
  EXPECT_EQ(back.options.along_road_fit, options.along_road_fit);
  EXPECT_DOUBLE_EQ(back.options.along_road_fit_range_m, 0.15);
  EXPECT_EQ(back.options.along_road_fit_steps_per_side, 5);
  EXPECT_EQ(back.options.along_road_fit_windows, 4);
  EXPECT_EQ(back.result.along_road_fit.windows, 2);
  EXPECT_TRUE(back.result.along_road_fit.done);
  EXPECT_TRUE(back.result.along_road_fit.moved);
  EXPECT_DOUBLE_EQ(back.result.along_road_fit.curvature, 8.0);
  EXPECT_DOUBLE_EQ(back.result.along_road_fit.rise, 0.32);
  EXPECT_DOUBLE_EQ(back.result.along_road_fit.shift_m, -0.012);
  EXPECT_DOUBLE_EQ(back.result.along_road_fit.optimum_total, 1.9);
  EXPECT_DOUBLE_EQ(back.result.marking_relief_m_per_intensity, result.marking_relief_m_per_intensity);
  EXPECT_EQ(back.record.config_file, "cfg.yaml");
  // The self-checks, which the verdict reads.
  const RepeatabilityCheck& starts = back.result.checks.repeatability;
  EXPECT_TRUE(starts.run);
  EXPECT_EQ(starts.not_run, "2 of 3 starts ran");
  ASSERT_EQ(starts.starts.size(), 2u);
  EXPECT_TRUE(starts.starts[0].kept);
  EXPECT_FALSE(starts.starts[1].converged);
  EXPECT_EQ(starts.starts[1].message, "the optimum lies on the search bounds");
  EXPECT_TRUE(starts.starts[1].start_offset.isApprox(result.checks.repeatability.starts[1].start_offset));
  EXPECT_TRUE(starts.starts[1].from_kept.isApprox(result.checks.repeatability.starts[1].from_kept));
  EXPECT_EQ(starts.converged, 1);
  EXPECT_DOUBLE_EQ(starts.largest_m, 0.0032);
  EXPECT_TRUE(back.result.checks.stereo.run);
  EXPECT_EQ(back.result.checks.stereo.second, "image_01");
  EXPECT_TRUE(back.result.checks.stereo.mismatch.isApprox(result.checks.stereo.mismatch));
  EXPECT_DOUBLE_EQ(back.result.checks.stereo.mismatch_deg, 0.021);
  EXPECT_FALSE(back.result.checks.split.run);
  EXPECT_EQ(back.result.checks.split.not_run, "turned off (--no-split-check)");
  EXPECT_EQ(JudgeCalibration(back.result).reasons, verdict.reasons);
  EXPECT_EQ(back.options.checks.starts, 5);
  EXPECT_FALSE(back.options.checks.split);
  EXPECT_DOUBLE_EQ(back.options.checks.time_budget_s, 123.0);
}

TEST(CalibrationJsonRead, ABrokenFileNamesTheFileAndTheField) {
  const std::filesystem::path dir = test::ScratchDir("json_broken");
  EXPECT_THROW(ReadCalibrationJson(dir / "absent.json"), InputError);
  {
    std::ofstream out(dir / "bad.json");
    out << "{ not json";
  }
  EXPECT_THROW(ReadCalibrationJson(dir / "bad.json"), InputError);
  {
    std::ofstream out(dir / "twice.json");
    out << R"({"status": "converged", "status": "failed"})";
  }
  try {
    ReadCalibrationJson(dir / "twice.json");
    ADD_FAILURE() << "a key given twice was read";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("key 'status' is given twice"), std::string::npos)
        << error.what();
  }
  nlohmann::json json = CalibrationToJson(SampleResult(), CalibrationRecord{});
  json.erase("T_cam_vehicle");
  WriteJsonFile(json, dir / "missing.json");
  try {
    ReadCalibrationJson(dir / "missing.json");
    FAIL() << "no exception";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("missing.json"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("T_cam_vehicle"), std::string::npos) << error.what();
  }
}

TEST(CalibrationJsonRead, AMatrixThatIsNoSensorsPoseIsRefused) {
  // Read unchecked, a translation of 1e30 m would reach the ray caster, which aborts on it.
  const std::filesystem::path dir = test::ScratchDir("json_far_matrix");
  nlohmann::json json = CalibrationToJson(SampleResult(), CalibrationRecord{});
  json["T_cam_vehicle"]["matrix"][3] = 1e30;
  WriteJsonFile(json, dir / "far.json");
  try {
    ReadCalibrationJson(dir / "far.json");
    FAIL() << "no exception";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("far.json"), std::string::npos) << what;
    EXPECT_NE(what.find("'T_cam_vehicle.matrix' is not a sensor's pose on a vehicle"),
              std::string::npos)
        << what;
  }
}

TEST(CalibrationJsonRead, AWholeNumberOutOfRangeIsRefused) {
  // Found by fuzzing: converting 1e30 to an int is undefined behaviour, not an error.
  const std::filesystem::path dir = test::ScratchDir("json_whole_numbers");
  nlohmann::json json = CalibrationToJson(SampleResult(), CalibrationRecord{});
  for (const char* field : {"evaluations", "frames", "trace"}) {
    nlohmann::json bad = json;
    bad["optimisation"]["evaluations"] = std::string(field) == "evaluations" ? nlohmann::json(1e30)
                                                                             : bad["optimisation"]["evaluations"];
    if (std::string(field) == "frames") bad["frames"] = {1, 1e30};
    if (std::string(field) == "trace") bad["trace"]["rows"] = {{1e30, 0, 1.0, 0, 0, 0, 0, 0, 0}};
    WriteJsonFile(bad, dir / "bad.json");
    try {
      ReadCalibrationJson(dir / "bad.json");
      ADD_FAILURE() << field << ": no exception";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("is not a whole number within range"), std::string::npos)
          << error.what();
    }
  }
}

TEST(CalibrationJsonRead, AnUnknownCostFormNamesTheFieldAndTheForms) {
  const std::filesystem::path dir = test::ScratchDir("json_unknown_form");
  CalibrationRecord record;
  record.options = CalibrationOptions{};
  nlohmann::json json = CalibrationToJson(SampleResult(), record);
  ASSERT_EQ(json["configuration"]["costs"]["plane_form"], "huber");
  json["configuration"]["costs"]["plane_form"] = "signed";
  WriteJsonFile(json, dir / "form.json");
  try {
    ReadCalibrationJson(dir / "form.json");
    FAIL() << "no exception";
  } catch (const InputError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("form.json"), std::string::npos) << what;
    EXPECT_NE(what.find("configuration.costs.plane_form"), std::string::npos) << what;
    EXPECT_NE(what.find("signed_sum"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace roadcalib
