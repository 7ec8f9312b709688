// The map against the LiDAR's own view of what the camera sees. On a drive whose LiDAR sees the
// whole scene but whose map is built from a part of every sweep only (`--lidar-azimuth 90:270`,
// the rear half), the rest of each image's own scan is what the camera saw, at the image's
// instant, with the LiDAR's depth. Placed with the ground truth and measured against the map as
// the geometry cost measures stereo's points (min(d, tau)^2 / tau^2, the distance to the map's
// nearest disc), it gives the geometry cost with perfect depth: where its optimum lies off the
// truth, the map itself is off where the camera looks (the odometry between the image and the
// later sweeps that mapped its road, the LiDAR's mounting, its elevations), apart from anything
// stereo does. The same sweep with stereo's points on the same map gives what stereo adds.
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "calib/map/voxel_grid.h"
#include "calib/optim/extrinsic_perturbation.h"
#include "calib/optim/minimizer.h"
#include "calib/optim/parabola_fit.h"
#include "experiments/workbench/experiments.h"
#include "experiments/workbench/output.h"
#include "experiments/workbench/workbench.h"
#include "render/geometry/rigid_transform.h"
#include "report/plots/line_plot.h"

namespace roadcalib::experiments {
namespace {

constexpr double kMaxScanOffsetS = 0.05;  // the scan must be this close to the image in time

struct ScanOnMapConfig {
  double min_depth_m = 4.0;  // the stereo points' depth range (StereoPointOptions)
  double max_depth_m = 25.0;
  double voxel_m = 0.1;      // one mean point per voxel, as stereo's are thinned
  int steps_per_side = 15;
  double range_m = 0.15;     // each translation swept over +-range
  double range_deg = 1.5;
  int max_evaluations = 600;  // of the six-parameter minimisation
};

ScanOnMapConfig ConfigFor(ExperimentSize size) {
  ScanOnMapConfig config;
  if (size == ExperimentSize::kQuick) {
    config.steps_per_side = 3;
    config.max_evaluations = 80;
  }
  return config;
}

// The points of the image's own scan that the map leaves out (outside the drive's azimuth crop)
// and the camera sees at the truth, in frame `cam` at the image's instant: each point moved by
// the odometry from its own time to the image's.
std::vector<Eigen::Vector3f> ScanPointsInView(const Drive& drive, double image_time_s, const PinholeCamera& camera,
                                              const ScanOnMapConfig& config) {
  const ScanRecord* record = ScanNearTime(drive, image_time_s, kMaxScanOffsetS);
  if (record == nullptr || !drive.trajectory.Covers(image_time_s)) return {};
  Drive whole = drive;
  whole.lidar_azimuth_deg.reset();
  const LidarScan scan = whole.LoadScan(*record);
  const Eigen::Isometry3d T_cam_world = *drive.ground_truth_T_cam_vehicle *
                                        drive.trajectory.T_world_vehicle(image_time_s).inverse();
  const Eigen::Isometry3d& T_vehicle_lidar = drive.lidars[record->lidar_index].T_vehicle_lidar;
  std::vector<Eigen::Vector3f> points;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Eigen::Vector3f& q = scan.points_lidar[i];
    const double azimuth_deg = std::atan2(q.y(), q.x()) * kRadToDeg;
    if (drive.lidar_azimuth_deg->Contains(azimuth_deg)) continue;  // the map's part
    const double t = record->timestamp_s + (scan.HasPointTime() ? scan.time_offset_s[i] : 0.0);
    if (!drive.trajectory.Covers(t)) continue;
    const Eigen::Vector3d p = T_cam_world * drive.trajectory.T_world_vehicle(t) * T_vehicle_lidar *
                              q.cast<double>();
    if (p.z() < config.min_depth_m || p.z() > config.max_depth_m) continue;
    const double u = camera.fx * p.x() / p.z() + camera.cx;
    const double v = camera.fy * p.y() / p.z() + camera.cy;
    if (u < 0 || v < 0 || u >= camera.width || v >= camera.height) continue;
    points.push_back(p.cast<float>());
  }
  return VoxelMeans(points, AssignVoxels(points, config.voxel_m));
}

// The geometry cost of point sets (one per image, frame `cam`) at one extrinsic: the mean over
// the images of each one's mean truncated squared distance to the map.
class PointsOnMap {
 public:
  PointsOnMap(const CalibrationProblem& problem, std::vector<std::vector<Eigen::Vector3f>> points,
              double truncation_m)
      : problem_(&problem), points_(std::move(points)), tau_(truncation_m) {}

  double Cost(const Eigen::Isometry3d& T_cam_vehicle) const {
    double total = 0.0;
    int images = 0;
    for (std::size_t k = 0; k < points_.size(); ++k) {
      if (points_[k].empty()) continue;
      const Eigen::Isometry3f T_world_cam =
          (T_cam_vehicle * problem_->images()[k].T_vehicle_world).inverse().cast<float>();
      double sum = 0.0;
      for (const Eigen::Vector3f& p : points_[k]) {
        const double d = problem_->disc_index()->NearestDistance(T_world_cam * p, tau_);
        sum += d * d;
      }
      total += sum / (tau_ * tau_ * static_cast<double>(points_[k].size()));
      ++images;
    }
    return images > 0 ? total / images : 1.0;
  }
  std::size_t PointCount() const {
    std::size_t n = 0;
    for (const auto& image : points_) n += image.size();
    return n;
  }

 private:
  const CalibrationProblem* problem_;
  std::vector<std::vector<Eigen::Vector3f>> points_;
  double tau_;
};

struct AxisSweep {
  std::vector<double> offsets;  // m or deg
  std::vector<double> costs;
  double minimum = 0.0;         // parabola through the lowest sample and its neighbours
  bool at_end = false;          // the lowest sample is an end of the sweep
};

AxisSweep SweepAxis(const PointsOnMap& cost, const Eigen::Isometry3d& truth, int axis,
                    const ScanOnMapConfig& config) {
  AxisSweep sweep;
  const int n = config.steps_per_side;
  const double range = axis < 3 ? config.range_m : config.range_deg * kDegToRad;
  for (int step = -n; step <= n; ++step) {
    Vector6d delta = Vector6d::Zero();
    delta[axis] = range * step / n;
    sweep.offsets.push_back(axis < 3 ? delta[axis] : delta[axis] * kRadToDeg);
    sweep.costs.push_back(cost.Cost(PerturbExtrinsic(truth, delta)));
  }
  const auto lowest = static_cast<std::size_t>(
      std::min_element(sweep.costs.begin(), sweep.costs.end()) - sweep.costs.begin());
  sweep.minimum = sweep.offsets[lowest];
  sweep.at_end = lowest == 0 || lowest + 1 == sweep.costs.size();
  if (!sweep.at_end) {
    const double h = sweep.offsets[lowest + 1] - sweep.offsets[lowest];
    const Parabola parabola = FitParabola({-1.0, 0.0, 1.0}, {sweep.costs[lowest - 1],
                                                             sweep.costs[lowest],
                                                             sweep.costs[lowest + 1]});
    if (parabola.OpensUpwards()) sweep.minimum += h * parabola.Vertex();
  }
  return sweep;
}

struct SourceResult {  // one set of points (the scan's or stereo's) on the map
  std::string name;
  std::size_t points = 0;
  double cost_at_truth = 0.0;
  std::vector<AxisSweep> sweeps;  // six
  Vector6d optimum = Vector6d::Zero();  // the six-parameter minimum, from the truth
  double cost_at_optimum = 0.0;
};

SourceResult Measure(const std::string& name, const PointsOnMap& cost,
                     const Eigen::Isometry3d& truth, const ScanOnMapConfig& config,
                     const ProgressCallback& progress) {
  SourceResult result;
  result.name = name;
  result.points = cost.PointCount();
  result.cost_at_truth = cost.Cost(truth);
  for (int axis = 0; axis < 6; ++axis) {
    result.sweeps.push_back(SweepAxis(cost, truth, axis, config));
    ReportProgress(progress, "scan-on-map: " + name + " sweeps", static_cast<std::size_t>(axis + 1),
                   6);
  }
  MinimizerOptions minimizer;
  minimizer.initial_step << 0.02, 0.02, 0.02, 0.003, 0.003, 0.003;
  minimizer.max_evaluations = config.max_evaluations;
  const MinimizerResult found = Minimize(
      [&](const Vector6d& delta) { return cost.Cost(PerturbExtrinsic(truth, delta)); },
      Vector6d::Zero(), minimizer);
  result.optimum = found.x;
  result.cost_at_optimum = found.value;
  ReportProgress(progress, "scan-on-map: " + name + " minimised", 1, 1);
  return result;
}

std::vector<std::string> AxisCells(const Vector6d& delta) {
  std::vector<std::string> cells;
  for (int axis = 0; axis < 6; ++axis) {
    cells.push_back(axis < 3 ? fmt::format("{:+.3f}", delta[axis])
                             : fmt::format("{:+.2f}", delta[axis] * kRadToDeg));
  }
  return cells;
}

// The road's height in the map against the scan's, per band of depth: the map's road voxels
// averaged per cell of the world's ground plane, each road point of the scan (in the camera's
// view) against its cell. What the odometry does between the image and the sweeps of its road
// shows as an offset at every depth; a scanner's cone of elevations, or a LiDAR mounted pitched,
// as an offset that grows with the depth.
constexpr std::array<double, 6> kDepthBandsM = {4, 8, 12, 16, 20, 25};
constexpr double kRoadCellM = 0.25;

struct RoadHeights {  // per image: per band, the map's height minus the scan's, metres
  std::vector<std::array<std::vector<double>, kDepthBandsM.size() - 1>> per_image;
};

std::int64_t GroundCell(const Eigen::Vector3f& p) {
  const auto ix = static_cast<std::int64_t>(std::floor(p.x() / kRoadCellM));
  const auto iy = static_cast<std::int64_t>(std::floor(p.y() / kRoadCellM));
  return (ix << 32) ^ (iy & 0xffffffffLL);
}

RoadHeights CompareRoadHeights(const CalibrationProblem& problem, const Eigen::Isometry3d& truth,
                               const std::vector<std::vector<Eigen::Vector3f>>& scan_points) {
  std::unordered_map<std::int64_t, std::pair<double, int>> cells;
  for (const Eigen::Vector3f& v : problem.road_voxels_world()) {
    auto& cell = cells[GroundCell(v)];
    cell.first += v.z();
    ++cell.second;
  }
  RoadHeights heights;
  for (std::size_t k = 0; k < scan_points.size(); ++k) {
    heights.per_image.emplace_back();
    const Eigen::Isometry3f T_world_cam =
        (truth * problem.images()[k].T_vehicle_world).inverse().cast<float>();
    for (const Eigen::Vector3f& p_cam : scan_points[k]) {
      const Eigen::Vector3f p = T_world_cam * p_cam;
      const auto found = cells.find(GroundCell(p));
      if (found == cells.end()) continue;
      const double difference = found->second.first / found->second.second - p.z();
      if (std::abs(difference) > 0.3) continue;  // not the road's own surface
      for (std::size_t b = 0; b + 1 < kDepthBandsM.size(); ++b) {
        if (p_cam.z() >= kDepthBandsM[b] && p_cam.z() < kDepthBandsM[b + 1]) {
          heights.per_image.back()[b].push_back(difference);
        }
      }
    }
  }
  return heights;
}

double MedianOf(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  const auto middle = values.begin() + static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace

ExperimentOutput RunScanOnMap(const ExperimentInput& input) {
  const auto start = std::chrono::steady_clock::now();
  const Drive& drive = *input.drive;
  if (!drive.ground_truth_T_cam_vehicle) {
    throw std::invalid_argument("scan-on-map: drive " + drive.name +
                                " has no ground truth to place its scans with");
  }
  if (!drive.lidar_azimuth_deg) {
    throw std::invalid_argument(
        "scan-on-map: drive " + drive.name +
        " is not cropped (--lidar-azimuth): the map would hold the very points it is compared with");
  }
  const ScanOnMapConfig config = ConfigFor(input.size);
  CalibrationOptions options = BaseOptions(input);
  options.costs.use_geometry = true;  // the map's surface (its disc index) is what is measured
  const CalibrationProblem problem(drive, options, input.progress);
  RequireUsable(problem, drive, "scan-on-map");
  const Eigen::Isometry3d& truth = *drive.ground_truth_T_cam_vehicle;

  std::vector<std::vector<Eigen::Vector3f>> scan_points, stereo_points;
  for (const CostImage& image : problem.images()) {
    const auto frame = std::find_if(drive.frames.begin(), drive.frames.end(), [&](const StereoFrame& f) {
      return f.frame_index == image.frame_index;
    });
    scan_points.push_back(frame == drive.frames.end()
                              ? std::vector<Eigen::Vector3f>{}
                              : ScanPointsInView(drive, frame->timestamp_s,
                                                 problem.camera(), config));
    stereo_points.push_back(image.stereo_points_cam);
  }
  const double tau = options.costs.geometry.truncation_m;
  const PointsOnMap scan_cost(problem, scan_points, tau);
  if (scan_cost.PointCount() == 0) {
    throw std::invalid_argument("scan-on-map: no point of drive " + drive.name +
                                "'s scans lies in the camera's view outside the azimuth crop "
                                "(are its scans cropped already?)");
  }
  const PointsOnMap stereo_cost(problem, stereo_points, tau);
  std::vector<SourceResult> results;
  results.push_back(Measure("scan", scan_cost, truth, config, input.progress));
  results.push_back(Measure("stereo", stereo_cost, truth, config, input.progress));

  const RoadHeights road = CompareRoadHeights(problem, truth, scan_points);

  ExperimentOutput output;
  std::filesystem::create_directories(input.out);
  CsvTable road_table({"image", "frame", "depth_low_m", "depth_high_m", "points",
                       "median_map_minus_scan_m"});
  std::vector<std::vector<std::string>> road_rows;
  std::vector<std::string> median_row = {"median over the images"};
  for (std::size_t b = 0; b + 1 < kDepthBandsM.size(); ++b) {
    std::vector<double> medians;
    for (std::size_t k = 0; k < road.per_image.size(); ++k) {
      const std::vector<double>& values = road.per_image[k][b];
      if (values.size() < 30) continue;
      medians.push_back(MedianOf(values));
      road_table.AddRow({std::to_string(k + 1), std::to_string(problem.images()[k].frame_index),
                         Number(kDepthBandsM[b]), Number(kDepthBandsM[b + 1]),
                         std::to_string(values.size()), Number(medians.back())});
    }
    median_row.push_back(medians.empty() ? "-" : fmt::format("{:+.3f}", MedianOf(medians)));
  }
  for (std::size_t k = 0; k < road.per_image.size(); ++k) {
    std::vector<std::string> row = {fmt::format("{} (frame {})", k + 1,
                                                problem.images()[k].frame_index)};
    for (std::size_t b = 0; b + 1 < kDepthBandsM.size(); ++b) {
      const std::vector<double>& values = road.per_image[k][b];
      row.push_back(values.size() < 30 ? "-" : fmt::format("{:+.3f}", MedianOf(values)));
    }
    road_rows.push_back(row);
  }
  road_rows.push_back(median_row);
  plots::LinePlot road_plot;
  road_plot.title = "The map's road minus the scan's, per image";
  road_plot.x_label = "depth [m]";
  road_plot.y_label = "map - scan [m]";
  road_plot.legend_position = plots::LegendPosition::kTopLeft;
  for (std::size_t k = 0; k < road.per_image.size(); ++k) {
    plots::Series series;
    series.name = fmt::format("frame {}", problem.images()[k].frame_index);
    series.markers = true;
    for (std::size_t b = 0; b + 1 < kDepthBandsM.size(); ++b) {
      const std::vector<double>& values = road.per_image[k][b];
      if (values.size() < 30) continue;
      series.x.push_back(0.5 * (kDepthBandsM[b] + kDepthBandsM[b + 1]));
      series.y.push_back(MedianOf(values));
    }
    if (!series.x.empty()) road_plot.series.push_back(series);
  }
  std::string spread_summary = "the map's road minus the scan's, median over the images per depth band:";
  for (std::size_t b = 1; b < median_row.size(); ++b) spread_summary += " " + median_row[b];
  spread_summary += " m";
  output.summary.push_back(spread_summary);
  CsvTable sweeps_table({"points", "axis", "offset", "unit", "cost"});
  CsvTable optimum_table({"points", "point_count", "cost_at_truth", "cost_at_optimum", "sweep_x_m",
                          "sweep_y_m", "sweep_z_m", "sweep_roll_deg", "sweep_pitch_deg",
                          "sweep_yaw_deg", "optimum_x_m", "optimum_y_m", "optimum_z_m",
                          "optimum_roll_deg", "optimum_pitch_deg", "optimum_yaw_deg"});
  std::vector<std::vector<std::string>> sweep_rows, optimum_rows;
  std::vector<plots::LinePlot> grid(6);
  for (int axis = 0; axis < 6; ++axis) {
    grid[axis].title = kXyzRpyNames[axis];
    grid[axis].x_label = axis < 3 ? "offset [m]" : "offset [deg]";
    grid[axis].y_label = "geometry cost";
    grid[axis].marker_x = 0.0;
    grid[axis].show_legend = axis == 0;
    grid[axis].legend_position = plots::LegendPosition::kTopCenter;
    grid[axis].width_px = 480;
    grid[axis].height_px = 340;
  }
  for (const SourceResult& result : results) {
    std::vector<std::string> row = {result.name, std::to_string(result.points),
                                    Number(result.cost_at_truth), Number(result.cost_at_optimum)};
    Vector6d sweep_minima;
    std::vector<std::string> sweep_cells = {result.name};
    for (int axis = 0; axis < 6; ++axis) {
      const AxisSweep& sweep = result.sweeps[axis];
      sweep_minima[axis] = axis < 3 ? sweep.minimum : sweep.minimum * kDegToRad;
      row.push_back(Number(sweep.minimum));
      sweep_cells.push_back(AxisCells(sweep_minima)[axis] + (sweep.at_end ? "*" : ""));
      for (std::size_t i = 0; i < sweep.offsets.size(); ++i) {
        sweeps_table.AddRow({result.name, kXyzRpyNames[axis], Number(sweep.offsets[i]),
                             axis < 3 ? "m" : "deg", Number(sweep.costs[i])});
      }
      plots::Series series;
      series.name = result.name == "scan" ? "the scan's points" : "stereo's points";
      series.x = sweep.offsets;
      series.y = sweep.costs;
      grid[axis].series.push_back(series);
    }
    for (int axis = 0; axis < 6; ++axis) {
      row.push_back(Number(axis < 3 ? result.optimum[axis] : result.optimum[axis] * kRadToDeg));
    }
    optimum_table.AddRow(row);
    sweep_rows.push_back(sweep_cells);
    std::vector<std::string> optimum_cells = {result.name, std::to_string(result.points),
                                              Fixed(result.cost_at_truth, 4),
                                              Fixed(result.cost_at_optimum, 4)};
    for (const std::string& cell : AxisCells(result.optimum)) optimum_cells.push_back(cell);
    optimum_rows.push_back(optimum_cells);
    const ExtrinsicError error =
        ErrorAgainst(truth, PerturbExtrinsic(truth, result.optimum));
    output.summary.push_back(fmt::format(
        "{} points: the geometry cost's optimum {:.3f} m and {:.2f} deg from the truth "
        "(x {:+.3f} y {:+.3f} z {:+.3f} m, roll {:+.2f} pitch {:+.2f} yaw {:+.2f} deg)",
        result.name, error.translation_m, error.rotation_rad * kRadToDeg, result.optimum[0],
        result.optimum[1], result.optimum[2], result.optimum[3] * kRadToDeg,
        result.optimum[4] * kRadToDeg, result.optimum[5] * kRadToDeg));
  }
  output.csv = {input.out / "scan_on_map.csv", input.out / "scan_on_map_sweeps.csv",
                input.out / "scan_on_map_road.csv"};
  optimum_table.Write(output.csv[0]);
  sweeps_table.Write(output.csv[1]);
  road_table.Write(output.csv[2]);
  output.png = {input.out / "scan_on_map.png", input.out / "scan_on_map_road.png"};
  plots::WritePlotGrid(grid, 3, output.png[0]);
  if (!road_plot.series.empty()) plots::WriteLinePlot(road_plot, output.png[1]);

  ExperimentPage page(
      "The map against the LiDAR's own view",
      fmt::format(
          "Drive {}: the map built from the scans' azimuths {} only; of each of the {} chosen "
          "images' own scan, the points outside that range that the camera sees at the truth, "
          "{:g}-{:g} m deep, one per {:g} m voxel, moved to the image's instant. The geometry cost "
          "(truncation {:g} m) with those points in place of stereo's is the cost with perfect "
          "depth: its optimum off the truth is the map's own error where the camera looks. "
          "Stereo's points on the same map beside it. Size: {}.",
          drive.name, drive.lidar_azimuth_deg->ToString(), problem.images().size(),
          config.min_depth_m, config.max_depth_m, config.voxel_m, tau, ToString(input.size)));
  NoteTunedOptions(input, &page);
  page.Section("The road: the map's height against the scan's");
  page.Paragraph(
      "Per image and band of depth, the median of the map's road height (its road voxels averaged "
      "per 0.25 m cell) minus the height of the scan's points in that cell (metres, + the map "
      "higher). The odometry between the image and the later sweeps that mapped its road shows "
      "as an offset at every depth, different from image to image; a scanner's cone of "
      "elevations or a LiDAR mounted pitched as an offset growing with the depth, the same in "
      "every image.");
  std::vector<std::string> road_header = {"image"};
  for (std::size_t b = 0; b + 1 < kDepthBandsM.size(); ++b) {
    road_header.push_back(fmt::format("{:g}-{:g} m", kDepthBandsM[b], kDepthBandsM[b + 1]));
  }
  page.Table(road_header, road_rows);
  if (!road_plot.series.empty()) {
    page.Figure(output.png[1].filename().string(), "The map's road minus the scan's, per image");
  }
  page.Section("Where each is lowest, each axis swept alone");
  page.Paragraph(fmt::format(
      "+-{:g} m and +-{:g} deg in {} steps a side, the minimum refined by a parabola through "
      "its neighbours; * marks a minimum at the end of the sweep. Axes of T_vehicle_cam in the "
      "vehicle frame, as calibrate reports its error.",
      config.range_m, config.range_deg, config.steps_per_side));
  page.Table({"points", "x [m]", "y [m]", "z [m]", "roll [deg]", "pitch [deg]", "yaw [deg]"},
             sweep_rows);
  page.Figure(output.png[0].filename().string(), "The geometry cost along each axis");
  page.Section("The six-parameter optimum");
  page.Paragraph("Nelder-Mead from the truth over all six parameters at once.");
  page.Table({"points", "count", "cost at the truth", "at the optimum", "x [m]", "y [m]", "z [m]",
              "roll [deg]", "pitch [deg]", "yaw [deg]"},
             optimum_rows);
  page.DataFiles(output.csv);
  output.html = input.out / "scan_on_map.html";
  page.Write(output.html);
  output.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return output;
}

}  // namespace roadcalib::experiments
