// The camera's direction of travel against the odometry's (calib/cost/travel_direction_cost.h):
// per pair of images, the angle between the two at the reference extrinsic, with the trajectory
// as loaded and as the calibration refines it (levelled on the road, registered), and the pitch
// and yaw of the extrinsic that f_travel alone prefers. What it shows: whether the stereo
// motion and the odometry agree with the reference, independently of any map.
#include <fmt/core.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/cost/travel_direction_cost.h"
#include "calib/map/odometry_refinement.h"
#include "calib/optim/extrinsic_perturbation.h"
#include "experiments/workbench/experiments.h"
#include "experiments/workbench/output.h"
#include "experiments/workbench/workbench.h"
#include "render/common/elapsed.h"
#include "report/plots/line_plot.h"

namespace roadcalib::experiments {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;

// The pitch and yaw (vehicle axes, degrees) that move `reference` to f_travel's lowest, on a grid
// of `step_deg` within +-range_deg, then again at a tenth of the step around the best.
std::pair<double, double> PreferredPitchYaw(const std::vector<TravelPair>& pairs,
                                            const Eigen::Isometry3d& reference,
                                            const TravelDirectionOptions& options) {
  double best_pitch = 0.0, best_yaw = 0.0;
  double best = TravelDirectionCost(pairs, reference, options);
  double step = 0.05, range = 1.5;
  for (int round = 0; round < 2; ++round) {
    const double centre_pitch = best_pitch, centre_yaw = best_yaw;
    const int n = static_cast<int>(std::lround(range / step));
    for (int i = -n; i <= n; ++i) {
      for (int j = -n; j <= n; ++j) {
        Vector6d delta = Vector6d::Zero();
        delta[4] = (centre_pitch + i * step) * kRadPerDeg;
        delta[5] = (centre_yaw + j * step) * kRadPerDeg;
        const double value = TravelDirectionCost(pairs, PerturbExtrinsic(reference, delta), options);
        if (value < best) {
          best = value;
          best_pitch = centre_pitch + i * step;
          best_yaw = centre_yaw + j * step;
        }
      }
    }
    range = step;
    step /= 10.0;
  }
  return {best_pitch, best_yaw};
}

}  // namespace

ExperimentOutput RunTravelDirection(const ExperimentInput& input) {
  const auto start = SteadyClock::now();
  const Drive& drive = *input.drive;
  const CalibrationOptions options = BaseOptions(input);
  const Eigen::Isometry3d reference =
      drive.ground_truth_T_cam_vehicle.value_or(drive.initial_T_cam_vehicle);
  const std::string reference_name =
      drive.ground_truth_T_cam_vehicle ? "the ground truth" : "the initial guess";
  const TravelDirectionOptions& travel = options.costs.travel;
  const std::vector<StereoMotion> motions =
      EstimateDriveMotions(drive, travel.motion, input.progress);
  if (motions.empty()) {
    throw std::invalid_argument("travel: the camera's motion could not be followed between any "
                                "two images of drive " + drive.name);
  }
  const OdometryRefinement refined = RefineOdometry(drive, options.map, input.progress);

  ExperimentOutput output;
  std::filesystem::create_directories(input.out);
  CsvTable table({"trajectory", "first_frame", "second_frame", "right_deg", "down_deg",
                  "angle_deg"});
  plots::LinePlot plot;
  plot.title = "Odometry's direction of travel less the camera's";
  plot.x_label = "first frame of the pair";
  plot.y_label = "odometry - camera [deg]";
  plot.legend_position = plots::LegendPosition::kBottomLeft;
  std::vector<std::vector<std::string>> rows;
  const std::vector<std::pair<std::string, const Trajectory*>> trajectories = {
      {"as loaded", &drive.trajectory}, {"refined", &refined.drive.trajectory}};
  for (const auto& [name, trajectory] : trajectories) {
    const std::vector<TravelPair> pairs = MakeTravelPairs(motions, *trajectory, travel);
    std::vector<double> right, down;
    plots::Series right_series, down_series;
    right_series.name = "to the right";
    down_series.name = "below";
    right_series.markers = down_series.markers = true;
    for (const TravelPair& pair : pairs) {
      const TravelResidual r = TravelDirectionResidual(pair, reference);
      table.AddRow({name, std::to_string(pair.first_frame), std::to_string(pair.second_frame),
                    Number(r.right_deg), Number(r.down_deg), Number(r.angle_deg)});
      right.push_back(r.right_deg);
      down.push_back(r.down_deg);
      right_series.x.push_back(pair.first_frame);
      right_series.y.push_back(r.right_deg);
      down_series.x.push_back(pair.first_frame);
      down_series.y.push_back(r.down_deg);
    }
    if (pairs.empty()) continue;
    if (trajectory == &drive.trajectory) {  // the refined one's lie on top of them
      plot.series.push_back(right_series);
      plot.series.push_back(down_series);
    }
    const auto [pitch, yaw] = PreferredPitchYaw(pairs, reference, travel);
    rows.push_back({name, std::to_string(pairs.size()), Fixed(Quantile(right, 0.5), 3),
                    Fixed(Quantile(down, 0.5), 3), Fixed(pitch, 3), Fixed(yaw, 3)});
    output.summary.push_back(fmt::format(
        "trajectory {}: over {} pairs the odometry's direction lies {:+.3f} deg to the right of "
        "the camera's and {:+.3f} deg below it (medians) at {}; f_travel is lowest {:+.3f} deg "
        "in pitch and {:+.3f} deg in yaw from it",
        name, pairs.size(), Quantile(right, 0.5), Quantile(down, 0.5), reference_name, pitch,
        yaw));
  }
  output.csv = {input.out / "travel_direction.csv"};
  table.Write(output.csv[0]);
  const std::filesystem::path plot_file = input.out / "travel_direction.png";
  if (!plot.series.empty()) {
    plots::WriteLinePlot(plot, plot_file);
    output.png.push_back(plot_file);
  }
  ExperimentPage page(
      "The direction of travel",
      fmt::format("Drive {}: the camera's own motion between frames {} apart (stereo, "
                  "calib/stereo/stereo_motion.h) against the odometry's between the same "
                  "images, seen in the camera through {}. The pitch and yaw are those, in the "
                  "vehicle's axes, by which the extrinsic would move for the travel cost alone. "
                  "Size: {}.",
                  drive.name, travel.motion.frame_gap, reference_name, ToString(input.size)));
  NoteTunedOptions(input, &page);
  page.Table({"trajectory", "pairs", "right, median [deg]", "below, median [deg]",
              "preferred pitch [deg]", "preferred yaw [deg]"},
             rows);
  if (!plot.series.empty()) {
    page.Figure(plot_file.filename().string(),
                "Per pair, the odometry's direction (the trajectory as loaded) less the camera's, at " +
                    reference_name);
  }
  page.DataFiles(output.csv);
  output.html = input.out / "travel_direction.html";
  page.Write(output.html);
  output.seconds = SecondsSince(start);
  return output;
}

}  // namespace roadcalib::experiments
