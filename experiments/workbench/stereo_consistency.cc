// Stereo consistency (the paper's Table I): the left and the right rectified cameras calibrated
// independently, each from its own initial guess. Rectified cameras differ by the baseline along
// the camera's x axis only, so the difference of the two results against that known offset is
// an error measure that needs no ground truth.
#include <fmt/core.h>

#include <chrono>

#include "experiments/workbench/experiments.h"
#include "experiments/workbench/output.h"
#include "experiments/workbench/workbench.h"
#include "report/plots/line_plot.h"

namespace roadcalib::experiments {
namespace {

// Table I's columns: T_vehicle_cam as X, Y, Z (m) and roll, pitch, yaw (deg).
std::vector<std::string> TableRow(const std::string& label, const Vector6d& v) {
  std::vector<std::string> row = {label};
  for (int a = 0; a < 6; ++a) row.push_back(Fixed(a < 3 ? v[a] : v[a] * kRadToDeg, a < 3 ? 4 : 3));
  return row;
}

std::vector<std::string> CsvRow(const std::string& label, const Vector6d& v) {
  std::vector<std::string> row = {label};
  for (int a = 0; a < 6; ++a) row.push_back(Number(a < 3 ? v[a] : v[a] * kRadToDeg));
  return row;
}

plots::Series Trace(const CalibrationResult& result, const std::string& name) {
  plots::Series series;
  series.name = name;
  for (const TraceEntry& entry : result.trace) {
    // The plane-first stage's totals are f_plane alone, about 0.3 against f_sum's 90-120: drawn,
    // they squash the axis until the search's curves are flat lines (as in the report's plot).
    if (entry.level == kPlaneFirstLevel) continue;
    series.x.push_back(entry.evaluation);
    series.y.push_back(entry.total);
  }
  return series;
}

}  // namespace

ExperimentOutput RunStereoConsistency(const ExperimentInput& input) {
  const auto start = std::chrono::steady_clock::now();
  if (input.partner_drive == nullptr) {
    throw std::invalid_argument("stereo: the drive loaded with the partner camera is missing");
  }
  const Drive& left = *input.drive;
  const Drive& right = *input.partner_drive;
  const CalibrationOptions options = BaseOptions(input);
  ReportProgress(input.progress, "stereo: calibrating " + left.camera_name, 0, 2);
  const CalibrationResult a = Calibrate(left, left.initial_T_cam_vehicle, options,
                                        CalibrationCallbacks{input.progress, {}});
  ReportProgress(input.progress, "stereo: calibrating " + right.camera_name, 1, 2);
  const CalibrationResult b = Calibrate(right, right.initial_T_cam_vehicle, options,
                                        CalibrationCallbacks{input.progress, {}});
  ReportProgress(input.progress, "stereo: calibrating " + right.camera_name, 2, 2);

  // As Table I: per component, first camera minus second, of T_vehicle_cam.
  const Vector6d first = ToXyzRpy(a.T_cam_vehicle.inverse());
  const Vector6d second = ToXyzRpy(b.T_cam_vehicle.inverse());
  const Vector6d difference = first - second;
  // What the difference should be: the partner sits at partner_x_m along the first camera's x
  // axis (turned into the vehicle frame by the first camera's rotation), with no rotation.
  const Eigen::Vector3d partner_in_cam(left.stereo.partner_x_m, 0.0, 0.0);
  const Eigen::Matrix3d R_vehicle_cam = left.ground_truth_T_cam_vehicle
                                            ? left.ground_truth_T_cam_vehicle->inverse().linear()
                                            : a.T_cam_vehicle.inverse().linear();
  Vector6d expected = Vector6d::Zero();
  expected.head<3>() = -(R_vehicle_cam * partner_in_cam);
  const Vector6d error = (difference - expected).cwiseAbs();
  // The same as one rigid comparison: the estimated T_first_second against the baseline.
  Eigen::Isometry3d expected_T_first_second = Eigen::Isometry3d::Identity();
  expected_T_first_second.translation() = partner_in_cam;
  const Eigen::Isometry3d T_first_second = a.T_cam_vehicle * b.T_cam_vehicle.inverse();
  const Eigen::Isometry3d mismatch = expected_T_first_second.inverse() * T_first_second;
  const double translation_error_m = mismatch.translation().norm();
  const double rotation_error_rad = RotationAngle(mismatch);

  ExperimentOutput output;
  std::filesystem::create_directories(input.out);
  CsvTable table({"row", "x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"});
  table.AddRow(CsvRow(left.camera_name, first));
  table.AddRow(CsvRow(right.camera_name, second));
  table.AddRow(CsvRow("difference", difference));
  table.AddRow(CsvRow("expected", expected));
  table.AddRow(CsvRow("error", error));
  CsvTable summary({"camera", "status", "evaluations", "final_cost", "seconds",
                    "translation_error_vs_truth_m", "rotation_error_vs_truth_deg"});
  for (const auto* pair : {&a, &b}) {
    const Drive& drive = pair == &a ? left : right;
    double seconds = 0.0;
    for (const StageTiming& timing : pair->timings) seconds += timing.seconds;
    std::string t_error, r_error;  // empty when the drive has no ground truth
    if (drive.ground_truth_T_cam_vehicle) {
      const ExtrinsicError e = ErrorAgainst(*drive.ground_truth_T_cam_vehicle, pair->T_cam_vehicle);
      t_error = Number(e.translation_m);
      r_error = Number(e.rotation_rad * kRadToDeg);
    }
    summary.AddRow({drive.camera_name, ToString(pair->status), std::to_string(pair->evaluations),
                    Number(pair->final_costs.total), Number(seconds), t_error, r_error});
  }
  CsvTable relative({"translation_error_m", "rotation_error_deg"});
  relative.AddRow({Number(translation_error_m), Number(rotation_error_rad * kRadToDeg)});
  output.csv = {input.out / "stereo_table.csv", input.out / "stereo_summary.csv",
                input.out / "stereo_relative.csv"};
  table.Write(output.csv[0]);
  summary.Write(output.csv[1]);
  relative.Write(output.csv[2]);

  plots::LinePlot convergence;
  convergence.title = "Convergence of both calibrations";
  convergence.x_label = "evaluation";
  convergence.y_label = "f_sum";
  convergence.series = {Trace(a, left.camera_name), Trace(b, right.camera_name)};
  output.png = {input.out / "stereo_convergence.png"};
  plots::WriteLinePlot(convergence, output.png[0]);

  ExperimentPage page(
      "Stereo consistency (Table I)",
      fmt::format("Drive {}: cameras {} and {} of the rectified pair calibrated independently, "
                  "each from its own initial guess. Their difference should be the baseline "
                  "({:.4f} m along the camera's x axis) and no rotation. Size: {}.",
                  left.name, left.camera_name, right.camera_name, left.stereo.BaselineM(),
                  ToString(input.size)));
  NoteTunedOptions(input, &page);
  page.Section("T_vehicle_cam of both cameras");
  page.Table({"", "X [m]", "Y [m]", "Z [m]", "roll [deg]", "pitch [deg]", "yaw [deg]"},
             {TableRow(left.camera_name, first), TableRow(right.camera_name, second),
              TableRow("difference", difference), TableRow("expected", expected),
              TableRow("error", error)});
  page.Paragraph(fmt::format("As one rigid transform: T_{0}_{1} is off the baseline by {2:.4f} m "
                             "and {3:.3f} deg. Calibrations: {0} {4}, {1} {5}.",
                             left.camera_name, right.camera_name, translation_error_m,
                             rotation_error_rad * kRadToDeg, ToString(a.status),
                             ToString(b.status)));
  page.Section("Convergence");
  page.Figure(output.png[0].filename().string(),
              "f_sum against the evaluation after the plane-first stage, both cameras");
  page.DataFiles(output.csv);
  output.html = input.out / "stereo.html";
  page.Write(output.html);
  output.summary.push_back(fmt::format("difference off the baseline by {:.4f} m, {:.3f} deg",
                                       translation_error_m, rotation_error_rad * kRadToDeg));
  output.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return output;
}

}  // namespace roadcalib::experiments
