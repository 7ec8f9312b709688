// Stereo depth against the LiDAR's: each frame's own scan, projected with the drive's ground truth
// into the calibrated camera, against the disparity the calibration computes for that frame. The
// geometry and plane costs take stereo's depth as the truth of the scene's shape, so a bias of
// the matcher's moves their optimum: a disparity a per cent too large on the road lowers the
// camera and pitches it, one too small on what stands beside the road moves it back along the
// road. Needs a drive whose scans see what the camera sees (KITTI 0002 or 0009 with the whole
// LiDAR), at the moment the image was taken.
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "calib/stereo/photometric_plane.h"
#include "calib/stereo/stereo_analysis.h"
#include "experiments/workbench/experiments.h"
#include "experiments/workbench/output.h"
#include "experiments/workbench/workbench.h"
#include "render/common/elapsed.h"
#include "report/plots/line_plot.h"

namespace roadcalib::experiments {
namespace {

// Bands of the LiDAR's disparity (pixels at full resolution).
constexpr std::array<double, 7> kBandEdgesPx = {8, 16, 24, 32, 40, 48, 64};
constexpr std::size_t kBands = kBandEdgesPx.size() - 1;
constexpr double kMaxScanOffsetS = 0.05;  // the scan must be this close to the image in time

struct Residuals {
  std::array<std::vector<double>, kBands> road;   // stereo minus LiDAR disparity, pixels
  std::array<std::vector<double>, kBands> other;
};

// One frame's road plane as stereo finds it, by one method, against the plane through its scan.
struct PlanePair {
  int frame = 0;
  std::string method;            // "disparity" (RANSAC on SGBM's) or "photometric" (refined)
  double lidar_height_m = 0.0;   // the camera's height above the plane
  double stereo_height_m = 0.0;
  double pitch_deg = 0.0;        // stereo's plane turned from the scan's, about the camera's x
  double roll_deg = 0.0;         // ... and about its z axis
};

// The least-squares plane y = a x + b z + c through road points in frame `cam` (y down), as a
// unit normal n (pointing up, n.y < 0) and the camera's height h with n.p + h = 0.
std::pair<Eigen::Vector3d, double> FitRoadPlane(const std::vector<Eigen::Vector3d>& points) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(points.size()), 3);
  Eigen::VectorXd y(static_cast<Eigen::Index>(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    A(row, 0) = points[k].x();
    A(row, 1) = points[k].z();
    A(row, 2) = 1.0;
    y(row) = points[k].y();
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(y);
  const Eigen::Vector3d n(c(0), -1.0, c(1));
  return {n / n.norm(), c(2) / n.norm()};
}

double Degrees(double radians) { return radians * 180.0 / M_PI; }

// The slope (degrees, + rising along the LiDAR's x) of the road in one scan between x_min and
// x_max, within 4 m of the LiDAR's path: z = a + b x + c y fitted to the points 1.3-2.2 m below
// the LiDAR, then three times to those within 5 cm of the fit. A scanner whose elevations are all
// off by one angle bends the road into a cone, and the road ahead and behind then slope apart
// by twice that angle.
std::optional<double> RoadSlopeDeg(const LidarScan& scan, double x_min, double x_max) {
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3f& q : scan.points_lidar) {
    if (q.x() >= x_min && q.x() <= x_max && std::abs(q.y()) < 4.0F && q.z() > -2.2F && q.z() < -1.3F) {
      points.push_back(q.cast<double>());
    }
  }
  Eigen::Vector3d c(-1.73, 0.0, 0.0);
  double tolerance = 0.3;
  for (int pass = 0; pass < 4; ++pass, tolerance = 0.05) {
    Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Atz = Eigen::Vector3d::Zero();
    int used = 0;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d row(1.0, p.x(), p.y());
      if (std::abs(p.z() - row.dot(c)) > tolerance) continue;
      AtA += row * row.transpose();
      Atz += row * p.z();
      ++used;
    }
    if (used < 200) return std::nullopt;
    c = AtA.ldlt().solve(Atz);
  }
  return Degrees(std::atan(c(1)));
}

int BandOf(double disparity_px) {
  for (std::size_t b = 0; b < kBands; ++b) {
    if (disparity_px >= kBandEdgesPx[b] && disparity_px < kBandEdgesPx[b + 1]) {
      return static_cast<int>(b);
    }
  }
  return -1;
}

// A pixel whose 3x3 neighbourhood has a disparity everywhere, within 1 pixel: a smooth surface,
// not a depth edge (where the matcher and the LiDAR see different sides).
bool SmoothAt(const cv::Mat& disparity, int u, int v) {
  float low = 1e9F;
  float high = -1e9F;
  for (int dv = -1; dv <= 1; ++dv) {
    for (int du = -1; du <= 1; ++du) {
      const float d = disparity.at<float>(v + dv, u + du);
      if (!(d > 0.0F)) return false;
      low = std::min(low, d);
      high = std::max(high, d);
    }
  }
  return high - low <= 1.0F;
}

struct RoadSlopes {  // one scan's road ahead of the LiDAR and behind it, and stereo's
  int frame = 0;
  std::optional<double> ahead_deg;  // none where the scans are cropped to the rear
  double behind_deg = 0.0;
  double stereo_deg = 0.0;  // stereo's road plane in the LiDAR's frame, by the ground truth
};

// The slope (degrees, + rising along the LiDAR's x) of stereo's road plane, carried into the
// LiDAR's frame with the ground truth. Against the scan's road behind the LiDAR it is the pitch a
// calibration from the rear of the car finds at the ground truth.
double StereoSlopeDeg(const RoadPlane& plane, const Eigen::Isometry3d& T_cam_lidar) {
  const Eigen::Vector3d n = T_cam_lidar.rotation().transpose() * plane.normal;
  return Degrees(std::atan(-n.x() / n.z()));
}

void AddFrame(const Drive& drive, const StereoFrame& frame, const StereoAnalysisOptions& options,
              Residuals* residuals, std::vector<PlanePair>* planes,
              std::vector<RoadSlopes>* slopes) {
  const ScanRecord* record = ScanNearTime(drive, frame.timestamp_s, kMaxScanOffsetS);
  if (record == nullptr) return;
  StereoImages images;
  const ImageAnalysis analysis = AnalyseImage(drive, frame, options, &images);
  std::vector<Eigen::Vector3d> road_points;  // the scan's, on the road mask, 5-25 m ahead
  const LidarScan scan = drive.LoadScan(*record);
  const std::optional<double> ahead = RoadSlopeDeg(scan, 5.0, 25.0);
  const std::optional<double> behind = RoadSlopeDeg(scan, -25.0, -5.0);
  const Eigen::Isometry3d T_cam_lidar =
      drive.T_cam_lidar(record->lidar_index, *drive.ground_truth_T_cam_vehicle);
  if (behind && analysis.plane.found) {
    slopes->push_back({frame.frame_index, ahead, *behind, StereoSlopeDeg(analysis.plane, T_cam_lidar)});
  }
  const PinholeCamera& camera = drive.stereo.camera;
  for (const Eigen::Vector3f& q : scan.points_lidar) {
    const Eigen::Vector3d p = T_cam_lidar * q.cast<double>();
    if (p.z() < 1.0) continue;
    const int u = static_cast<int>(std::lround(camera.fx * p.x() / p.z() + camera.cx));
    const int v = static_cast<int>(std::lround(camera.fy * p.y() / p.z() + camera.cy));
    if (u < 1 || v < 1 || u >= images.disparity.cols - 1 || v >= images.disparity.rows - 1) continue;
    const double lidar_px = drive.stereo.DisparityFromDepth(p.z());
    const int band = BandOf(lidar_px);
    if (band < 0 || !SmoothAt(images.disparity, u, v)) continue;
    const double residual = images.disparity.at<float>(v, u) - lidar_px;
    const bool road = !images.road_mask.empty() && images.road_mask.at<uchar>(v, u) != 0;
    (road ? residuals->road : residuals->other)[static_cast<std::size_t>(band)].push_back(residual);
    if (road && p.z() > 5.0 && p.z() < 25.0) road_points.push_back(p);
  }
  if (!analysis.plane.found || road_points.size() < 200) return;
  const auto [normal, height] = FitRoadPlane(road_points);
  auto add = [&](const std::string& method, const RoadPlane& plane) {
    const Eigen::Vector3d& n = plane.normal;
    planes->push_back({frame.frame_index, method, height, plane.distance_m,
                       Degrees(std::atan2(n.z(), -n.y()) - std::atan2(normal.z(), -normal.y())),
                       Degrees(std::atan2(n.x(), -n.y()) - std::atan2(normal.x(), -normal.y()))});
  };
  add("disparity", analysis.plane);
  const PhotometricPlaneResult refined =
      RefineRoadPlanePhotometric(images.image, images.partner, images.road_mask, drive.stereo,
                                 analysis.plane, options.photometric_plane);
  if (refined.refined) add("photometric", refined.plane);

}

// Each scan's road slopes along the drive: the road's own grade shows as what they share, a
// cone of elevations as a constant gap between ahead and behind.
plots::LinePlot SlopePlot(const std::vector<RoadSlopes>& slopes) {
  plots::LinePlot plot;
  plot.title = "The road's slope along the LiDAR's x, per scan";
  plot.x_label = "frame";
  plot.y_label = "slope [deg]";
  plots::Series ahead{"scan, 5-25 m ahead"}, behind{"scan, 5-25 m behind"}, stereo{"stereo's plane"};
  for (const RoadSlopes& slope : slopes) {
    if (slope.ahead_deg) {
      ahead.x.push_back(slope.frame);
      ahead.y.push_back(*slope.ahead_deg);
    }
    behind.x.push_back(slope.frame);
    behind.y.push_back(slope.behind_deg);
    stereo.x.push_back(slope.frame);
    stereo.y.push_back(slope.stereo_deg);
  }
  for (plots::Series* series : {&ahead, &behind, &stereo}) {
    series->markers = true;
    if (!series->x.empty()) plot.series.push_back(*series);
  }
  return plot;
}

}  // namespace

ExperimentOutput RunStereoDepth(const ExperimentInput& input) {
  const auto start = SteadyClock::now();
  const Drive& drive = *input.drive;
  if (!drive.ground_truth_T_cam_vehicle) {
    throw std::invalid_argument("stereo-depth: drive " + drive.name +
                                " has no ground truth to project its scans with");
  }
  CalibrationOptions options = BaseOptions(input);
  // The analysis's plane is SGBM's; the photometric refinement is applied here, beside it.
  options.selection.analysis.photometric_plane.enabled = false;
  // Every frame at full size, every tenth (at most 3) for a quick look.
  std::vector<const StereoFrame*> frames;
  const std::size_t step = input.size == ExperimentSize::kFull ? 1 : 10;
  for (std::size_t k = 0; k < drive.frames.size(); k += step) frames.push_back(&drive.frames[k]);
  if (input.size == ExperimentSize::kQuick && frames.size() > 3) frames.resize(3);
  Residuals residuals;
  std::vector<PlanePair> planes;
  std::vector<RoadSlopes> slopes;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    AddFrame(drive, *frames[k], options.selection.analysis, &residuals, &planes, &slopes);
    ReportProgress(input.progress, "stereo-depth: frames", k + 1, frames.size());
  }

  ExperimentOutput output;
  std::filesystem::create_directories(input.out);
  CsvTable table({"surface", "band_low_px", "band_high_px", "depth_m", "points",
                  "median_residual_px", "q25_px", "q75_px", "median_residual_percent"});
  std::vector<std::vector<std::string>> rows;
  plots::LinePlot plot;
  plot.title = "Stereo disparity minus the LiDAR's, at the truth";
  plot.x_label = "LiDAR disparity [px]";
  plot.y_label = "median stereo - LiDAR [px]";
  plot.legend_position = plots::LegendPosition::kTopLeft;
  std::size_t points = 0;
  for (const bool road : {true, false}) {
    plots::Series series;
    series.name = road ? "road" : "beside the road";
    series.markers = true;
    for (std::size_t b = 0; b < kBands; ++b) {
      const std::vector<double>& values = road ? residuals.road[b] : residuals.other[b];
      points += values.size();
      if (values.size() < 20) continue;  // too few for a median worth a row
      const double mid = 0.5 * (kBandEdgesPx[b] + kBandEdgesPx[b + 1]);
      const double median = Quantile(values, 0.5);
      const std::vector<std::string> row = {
          road ? "road" : "other", Number(kBandEdgesPx[b]), Number(kBandEdgesPx[b + 1]),
          Number(drive.stereo.DepthFromDisparity(mid)), std::to_string(values.size()),
          Number(median), Number(Quantile(values, 0.25)), Number(Quantile(values, 0.75)),
          Number(100.0 * median / mid)};
      table.AddRow(row);
      rows.push_back({series.name, fmt::format("{:.0f}-{:.0f}", kBandEdgesPx[b], kBandEdgesPx[b + 1]),
                      Fixed(drive.stereo.DepthFromDisparity(mid), 1), std::to_string(values.size()),
                      Fixed(median, 3), Fixed(100.0 * median / mid, 2)});
      series.x.push_back(mid);
      series.y.push_back(median);
    }
    if (!series.x.empty()) plot.series.push_back(series);
  }
  // A drive whose scans see nothing of the camera's view (0013's, cropped to the rear) still has
  // its road behind the LiDAR to compare with stereo's plane.
  if (plot.series.empty() && slopes.empty()) {
    throw std::invalid_argument("stereo-depth: no scan point of drive " + drive.name +
                                " lands on a matched pixel and no scan has a road behind it "
                                "(does the LiDAR see the road, and is each image's scan taken with it?)");
  }
  CsvTable plane_table({"frame", "method", "lidar_height_m", "stereo_height_m",
                        "height_difference_m", "pitch_difference_deg", "roll_difference_deg"});
  std::map<std::string, std::vector<double>> height_differences, pitch_differences,
      roll_differences;
  for (const PlanePair& pair : planes) {
    plane_table.AddRow({std::to_string(pair.frame), pair.method, Number(pair.lidar_height_m),
                        Number(pair.stereo_height_m), Number(pair.stereo_height_m - pair.lidar_height_m),
                        Number(pair.pitch_deg), Number(pair.roll_deg)});
    height_differences[pair.method].push_back(pair.stereo_height_m - pair.lidar_height_m);
    pitch_differences[pair.method].push_back(pair.pitch_deg);
    roll_differences[pair.method].push_back(pair.roll_deg);
  }
  CsvTable slope_table({"frame", "slope_ahead_deg", "slope_behind_deg", "difference_deg",
                         "slope_stereo_deg", "stereo_minus_behind_deg"});
  std::vector<double> slope_differences;  // ahead - behind, where the scan has both
  std::vector<double> stereo_differences;  // stereo - behind
  for (const RoadSlopes& slope : slopes) {
    const std::string ahead = slope.ahead_deg ? Number(*slope.ahead_deg) : "";
    const std::string difference = slope.ahead_deg ? Number(*slope.ahead_deg - slope.behind_deg) : "";
    slope_table.AddRow({std::to_string(slope.frame), ahead, Number(slope.behind_deg), difference,
                        Number(slope.stereo_deg), Number(slope.stereo_deg - slope.behind_deg)});
    if (slope.ahead_deg) slope_differences.push_back(*slope.ahead_deg - slope.behind_deg);
    stereo_differences.push_back(slope.stereo_deg - slope.behind_deg);
  }
  output.csv = {input.out / "stereo_depth.csv", input.out / "stereo_depth_planes.csv",
                input.out / "stereo_depth_road_slopes.csv"};
  table.Write(output.csv[0]);
  plane_table.Write(output.csv[1]);
  slope_table.Write(output.csv[2]);
  const std::filesystem::path residual_plot = input.out / "stereo_depth.png";
  if (!plot.series.empty()) {
    output.png.push_back(residual_plot);
    plots::WriteLinePlot(plot, residual_plot);
  }
  const std::filesystem::path slope_plot = input.out / "stereo_depth_road_slopes.png";
  if (!slopes.empty()) {
    output.png.push_back(slope_plot);
    plots::WriteLinePlot(SlopePlot(slopes), slope_plot);
  }

  ExperimentPage page(
      "Stereo depth against the LiDAR's",
      fmt::format("Drive {}: {} frames' own scans projected with the ground truth into camera {}, "
                  "each point against the disparity at its pixel (smooth surfaces only: a 3x3 "
                  "neighbourhood within 1 pixel). The road is the stereo road mask. A positive "
                  "residual is a depth that stereo finds too short. Size: {}.",
                  drive.name, frames.size(), drive.camera_name, ToString(input.size)));
  NoteTunedOptions(input, &page);
  page.Section("Residuals per band of disparity");
  page.Table({"surface", "LiDAR disparity [px]", "depth [m]", "points", "median [px]",
              "median [% of disparity]"},
             rows);
  if (plot.series.empty()) {
    page.Paragraph("No scan point lands on a pixel stereo matched: the scans see nothing of the "
                   "camera's view.");
  } else {
    page.Figure(residual_plot.filename().string(),
                "Median of stereo's disparity minus the LiDAR's, per band");
  }
  page.Section("The road plane");
  page.Paragraph(
      "Per frame, the road plane from stereo against the plane through the scan's road points "
      "5-25 m ahead (medians over the frames; stereo_depth_planes.csv). 'disparity' is the plane "
      "fitted to SGBM's disparity, 'photometric' the same plane refined on the pair's "
      "intensities, as the calibration uses it (calib/stereo/photometric_plane.h).");
  std::vector<std::vector<std::string>> plane_rows;
  for (const auto& [method, heights] : height_differences) {
    plane_rows.push_back({method, std::to_string(heights.size()),
                          Fixed(1000.0 * Quantile(heights, 0.5), 1),
                          Fixed(Quantile(pitch_differences[method], 0.5), 3),
                          Fixed(Quantile(roll_differences[method], 0.5), 3)});
    output.summary.push_back(fmt::format(
        "{} plane: the camera {:+.1f} mm above the road against the scan's, pitch {:+.3f} deg, "
        "roll {:+.3f} deg (medians over {} frames)",
        method, 1000.0 * Quantile(heights, 0.5), Quantile(pitch_differences[method], 0.5),
        Quantile(roll_differences[method], 0.5), heights.size()));
  }
  page.Table({"plane", "frames", "height, stereo - scan [mm]", "pitch [deg]", "roll [deg]"},
             plane_rows);
  page.Section("The road ahead of the LiDAR and behind it");
  page.Paragraph(fmt::format(
      "Per scan, the road's slope 5-25 m ahead of the LiDAR minus its slope 5-25 m behind (within "
      "4 m of its path): a median {:+.3f} deg over {} scans (stereo_depth_road_slopes.csv). A "
      "scanner whose elevations are all off by one angle bends the road into a cone, and the two "
      "slopes then differ by twice that angle. Stereo's road plane, carried into the LiDAR's "
      "frame with the ground truth, minus the scan's road behind: a median {:+.3f} deg over {} "
      "scans, the pitch a calibration that sees only the road behind the car finds at the ground "
      "truth.",
      Quantile(slope_differences, 0.5), slope_differences.size(),
      Quantile(stereo_differences, 0.5), stereo_differences.size()));
  if (!slopes.empty()) {
    page.Figure(slope_plot.filename().string(), "The road's slopes per scan (stereo_depth_road_slopes.csv)");
  }
  output.summary.push_back(fmt::format(
      "the road's slope ahead of the LiDAR minus behind it: {:+.3f} deg (median over {} scans); "
      "stereo's road minus the scan's behind: {:+.3f} deg (median over {} scans)",
      Quantile(slope_differences, 0.5), slope_differences.size(),
      Quantile(stereo_differences, 0.5), stereo_differences.size()));
  page.DataFiles(output.csv);
  output.html = input.out / "stereo_depth.html";
  page.Write(output.html);
  output.summary.push_back(fmt::format("{} points compared over {} frames", points, frames.size()));
  output.seconds =
      SecondsSince(start);
  return output;
}

}  // namespace roadcalib::experiments
