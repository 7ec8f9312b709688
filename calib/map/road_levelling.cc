#include "calib/map/road_levelling.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "calib/map/sweep_poses.h"

namespace roadcalib {
namespace {

constexpr double kRadToDegrees = 180.0 / M_PI;

struct CellSum {
  double z = 0.0;
  double x = 0.0;
  double y = 0.0;
  int count = 0;
};

// One scan's road: the heights of its road cells (world), where the scan was.
struct ScanRoad {
  double time_s = 0.0;
  double distance_m = 0.0;                  // along the path from the trajectory's start
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // the LiDAR, world x and y
  Eigen::Vector2d along = Eigen::Vector2d::UnitX();  // the vehicle's heading, horizontal
  Eigen::Vector2d across = Eigen::Vector2d::UnitY();
  std::unordered_map<std::int64_t, double> heights;  // cell -> road height at the cell's centre
};

std::int64_t CellKey(long ix, long iy) {
  return (static_cast<std::int64_t>(ix) << 32) ^ static_cast<std::int64_t>(iy & 0xffffffffL);
}

Eigen::Vector2d CellCentre(std::int64_t key, double cell_m) {
  const auto ix = static_cast<std::int32_t>(key >> 32);
  const auto iy = static_cast<std::int32_t>(key & 0xffffffffL);
  return {(ix + 0.5) * cell_m, (iy + 0.5) * cell_m};
}

// z = c0 + c1 x + c2 y through the points (vehicle frame) within `tolerance` of `plane`.
std::optional<Eigen::Vector3d> FitHeightPlane(const std::vector<Eigen::Vector3d>& points,
                                              const Eigen::Vector3d& plane, double tolerance) {
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atz = Eigen::Vector3d::Zero();
  int used = 0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d row(1.0, p.x(), p.y());
    if (std::abs(p.z() - row.dot(plane)) > tolerance) continue;
    AtA += row * row.transpose();
    Atz += row * p.z();
    ++used;
  }
  if (used < 100) return std::nullopt;
  return Eigen::Vector3d(AtA.ldlt().solve(Atz));
}

Eigen::Isometry3d LidarPose(const Drive& drive, std::size_t lidar_index, double t_s) {
  return drive.trajectory.T_world_vehicle(t_s) * drive.lidars[lidar_index].T_vehicle_lidar;
}

// The road of one scan: its points near the path (de-skewed with the odometry), the lowest broad
// surface among them found by a plane fitted ever tighter from their 10th height percentile, and
// that plane's points averaged per cell (moved to the cell's centre along the plane).
std::optional<ScanRoad> ReadScanRoad(const Drive& drive, const ScanRecord& record,
                                     const RoadLevellingOptions& options) {
  const LidarScan scan = drive.LoadScan(record);
  const Eigen::Isometry3d T_world_vehicle = drive.trajectory.T_world_vehicle(record.timestamp_s);
  const Eigen::Isometry3d T_vehicle_world = T_world_vehicle.inverse();
  std::vector<Eigen::Vector3d> world, vehicle;
  SweepPoses poses(drive.trajectory, drive.lidars[record.lidar_index].T_vehicle_lidar,
                   record.timestamp_s);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Eigen::Vector3f& q = scan.points_lidar[i];
    const double range = std::hypot(q.x(), q.y());
    if (range < options.min_range_m || range > options.max_range_m) continue;
    const Eigen::Isometry3d* T_world_lidar = poses.At(scan.HasPointTime() ? scan.time_offset_s[i] : 0.0);
    if (T_world_lidar == nullptr) continue;
    const Eigen::Vector3d p = *T_world_lidar * q.cast<double>();
    const Eigen::Vector3d v = T_vehicle_world * p;
    if (std::abs(v.y()) > options.half_width_m) continue;
    world.push_back(p);
    vehicle.push_back(v);
  }
  if (vehicle.size() < 200) return std::nullopt;
  std::vector<double> heights;
  for (const Eigen::Vector3d& v : vehicle) heights.push_back(v.z());
  const auto tenth = heights.begin() + static_cast<long>(heights.size() / 10);
  std::nth_element(heights.begin(), tenth, heights.end());
  std::optional<Eigen::Vector3d> plane = Eigen::Vector3d(*tenth, 0.0, 0.0);
  for (const double tolerance : {0.3, 0.15, options.band_m, options.band_m}) {
    plane = FitHeightPlane(vehicle, *plane, tolerance);
    if (!plane) return std::nullopt;
  }
  // The plane's gradient in the world, to move each cell's mean point to its centre.
  const Eigen::Vector3d normal_world =
      T_world_vehicle.linear() * Eigen::Vector3d(-(*plane)(1), -(*plane)(2), 1.0);
  const Eigen::Vector2d gradient(-normal_world.x() / normal_world.z(),
                                 -normal_world.y() / normal_world.z());
  std::unordered_map<std::int64_t, CellSum> cells;
  for (std::size_t i = 0; i < vehicle.size(); ++i) {
    const Eigen::Vector3d& v = vehicle[i];
    if (std::abs(v.z() - Eigen::Vector3d(1.0, v.x(), v.y()).dot(*plane)) > options.band_m) continue;
    const Eigen::Vector3d& p = world[i];
    CellSum& cell = cells[CellKey(static_cast<long>(std::floor(p.x() / options.cell_m)),
                                  static_cast<long>(std::floor(p.y() / options.cell_m)))];
    cell.z += p.z();
    cell.x += p.x();
    cell.y += p.y();
    ++cell.count;
  }
  ScanRoad road;
  road.time_s = record.timestamp_s;
  road.distance_m = drive.trajectory.DistanceAtM(record.timestamp_s);
  const Eigen::Vector3d origin = LidarPose(drive, record.lidar_index, record.timestamp_s).translation();
  road.origin = origin.head<2>();
  Eigen::Vector2d heading = T_world_vehicle.linear().col(0).head<2>();
  if (heading.norm() < 1e-6) return std::nullopt;
  road.along = heading.normalized();
  road.across = Eigen::Vector2d(-road.along.y(), road.along.x());
  for (const auto& [key, sum] : cells) {
    if (sum.count < options.min_points_per_cell) continue;
    const Eigen::Vector2d mean(sum.x / sum.count, sum.y / sum.count);
    road.heights[key] = sum.z / sum.count + gradient.dot(CellCentre(key, options.cell_m) - mean);
  }
  if (road.heights.size() < static_cast<std::size_t>(options.min_common_cells)) return std::nullopt;
  return road;
}

// The height change of scan j's correction at a point: dz + along slope + across slope.
Eigen::Vector3d Row(const ScanRoad& road, const Eigen::Vector2d& point) {
  const Eigen::Vector2d offset = point - road.origin;
  return {1.0, road.along.dot(offset), road.across.dot(offset)};
}

struct CellEquation {  // corr_k(p) - corr_m(p) = residual
  Eigen::Vector2d point;
  double residual = 0.0;
};

struct PairCells {
  std::size_t k = 0;
  std::size_t m = 0;
  std::vector<CellEquation> cells;
};

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

PairCells ComparePair(const std::vector<ScanRoad>& roads, std::size_t k, std::size_t m,
                      const RoadLevellingOptions& options) {
  PairCells pair{k, m, {}};
  std::vector<CellEquation> all;
  for (const auto& [key, height_k] : roads[k].heights) {
    const auto found = roads[m].heights.find(key);
    if (found == roads[m].heights.end()) continue;
    all.push_back({CellCentre(key, options.cell_m), found->second - height_k});
  }
  std::vector<double> residuals;
  for (const CellEquation& cell : all) residuals.push_back(cell.residual);
  const double median = Median(residuals);
  for (const CellEquation& cell : all) {
    if (std::abs(cell.residual - median) <= options.max_cell_residual_m) pair.cells.push_back(cell);
  }
  if (pair.cells.size() < static_cast<std::size_t>(options.min_common_cells)) pair.cells.clear();
  return pair;
}

// The corrections that make the pairs agree, smooth and small (see the header), solved as one
// sparse least-squares problem.
std::vector<Eigen::Vector3d> Solve(const std::vector<ScanRoad>& roads,
                                   const std::vector<PairCells>& pairs,
                                   const RoadLevellingOptions& options, double* cone_rad) {
  // The last unknown: the LiDAR's cone, each return's height off by cone x its range (a
  // scanner's elevations all low, or a LiDAR pitched as seen behind it). Two sweeps see a cell at
  // different ranges, and where the range difference varies (cells across the road, a car
  // behind that hides the far road from some sweeps) the cone would otherwise go into the scans'
  // heights.
  const auto cone = static_cast<Eigen::Index>(3 * roads.size());
  const auto n = cone + 1;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  const auto add_block = [&](std::size_t i, std::size_t j, const Eigen::Matrix3d& block) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        if (block(r, c) != 0.0) {
          triplets.emplace_back(static_cast<Eigen::Index>(3 * i + r),
                                static_cast<Eigen::Index>(3 * j + c), block(r, c));
        }
      }
    }
  };
  const double cell_sigma_m = 0.01;
  for (const PairCells& pair : pairs) {
    if (pair.cells.empty()) continue;
    // A pair's cells are not independent (one pair's misfit is shared by all of them): each pair
    // weighs at most as much as 50 cells.
    const double weight = std::min(1.0, 50.0 / static_cast<double>(pair.cells.size())) /
                          (cell_sigma_m * cell_sigma_m);
    Eigen::Matrix3d kk = Eigen::Matrix3d::Zero(), mm = kk, km = kk;
    Eigen::Vector3d bk = Eigen::Vector3d::Zero(), bm = bk, kc = bk, mc = bk;
    double cc = 0.0, bc = 0.0;
    for (const CellEquation& cell : pair.cells) {
      const Eigen::Vector3d jk = Row(roads[pair.k], cell.point);
      const Eigen::Vector3d jm = Row(roads[pair.m], cell.point);
      const double jc = (cell.point - roads[pair.m].origin).norm() -
                        (cell.point - roads[pair.k].origin).norm();
      kk += weight * jk * jk.transpose();
      mm += weight * jm * jm.transpose();
      km -= weight * jk * jm.transpose();
      kc += weight * jk * jc;
      mc -= weight * jm * jc;
      cc += weight * jc * jc;
      bk += weight * jk * cell.residual;
      bm -= weight * jm * cell.residual;
      bc += weight * jc * cell.residual;
    }
    for (int r = 0; r < 3; ++r) {
      const auto row_k = static_cast<Eigen::Index>(3 * pair.k + r);
      const auto row_m = static_cast<Eigen::Index>(3 * pair.m + r);
      triplets.emplace_back(row_k, cone, kc(r));
      triplets.emplace_back(cone, row_k, kc(r));
      triplets.emplace_back(row_m, cone, mc(r));
      triplets.emplace_back(cone, row_m, mc(r));
    }
    triplets.emplace_back(cone, cone, cc);
    b(cone) += bc;
    add_block(pair.k, pair.k, kk);
    add_block(pair.m, pair.m, mm);
    add_block(pair.k, pair.m, km);
    add_block(pair.m, pair.k, km.transpose());
    b.segment<3>(static_cast<Eigen::Index>(3 * pair.k)) += bk;
    b.segment<3>(static_cast<Eigen::Index>(3 * pair.m)) += bm;
  }
  const Eigen::Vector3d smooth(1.0 / (options.smoothness_m * options.smoothness_m),
                               1.0 / (options.smoothness_rad * options.smoothness_rad),
                               1.0 / (options.smoothness_rad * options.smoothness_rad));
  const Eigen::Vector3d prior(1.0 / (options.prior_m * options.prior_m),
                              1.0 / (options.prior_rad * options.prior_rad),
                              1.0 / (options.prior_rad * options.prior_rad));
  // The height's second difference: an odometry's height error changes its rate slowly (a
  // trend costs nothing here; the one that a LiDAR's cone of elevations gives the pairs is
  // removed afterwards).
  const double bend = 1.0 / (options.bend_m * options.bend_m);
  triplets.emplace_back(cone, cone, 1.0 / (0.02 * 0.02));  // conditioning: a cone within a degree
  for (std::size_t j = 0; j < roads.size(); ++j) {
    add_block(j, j, Eigen::Matrix3d(prior.asDiagonal()));
    if (j + 1 < roads.size()) {
      add_block(j, j, Eigen::Matrix3d(smooth.asDiagonal()));
      add_block(j + 1, j + 1, Eigen::Matrix3d(smooth.asDiagonal()));
      add_block(j, j + 1, Eigen::Matrix3d((-smooth).asDiagonal()));
      add_block(j + 1, j, Eigen::Matrix3d((-smooth).asDiagonal()));
    }
    if (j + 2 < roads.size()) {
      const std::size_t index[3] = {j, j + 1, j + 2};
      const double weights[3] = {1.0, -2.0, 1.0};
      for (int a = 0; a < 3; ++a) {
        for (int c = 0; c < 3; ++c) {
          triplets.emplace_back(static_cast<Eigen::Index>(3 * index[a]),
                                static_cast<Eigen::Index>(3 * index[c]),
                                bend * weights[a] * weights[c]);
        }
      }
    }
  }
  Eigen::SparseMatrix<double> H(n, n);
  H.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(H);
  if (solver.info() != Eigen::Success) return {};
  const Eigen::VectorXd x = solver.solve(b);
  std::vector<Eigen::Vector3d> corrections(roads.size());
  for (std::size_t j = 0; j < roads.size(); ++j) {
    corrections[j] = x.segment<3>(static_cast<Eigen::Index>(3 * j));
  }
  *cone_rad = x(cone);
  return corrections;
}

// Keeps what the odometry does better than the road (header): the corrections' straight-line
// trend in height over the distance driven and their mean tilts are taken out.
void RemoveTrend(const std::vector<ScanRoad>& roads, std::vector<Eigen::Vector3d>* corrections) {
  Eigen::Matrix2d AtA = Eigen::Matrix2d::Zero();
  Eigen::Vector2d Atz = Eigen::Vector2d::Zero();
  Eigen::Vector2d mean_tilt = Eigen::Vector2d::Zero();
  for (std::size_t j = 0; j < roads.size(); ++j) {
    const Eigen::Vector2d row(1.0, roads[j].distance_m);
    AtA += row * row.transpose();
    Atz += row * (*corrections)[j].x();
    mean_tilt += (*corrections)[j].tail<2>();
  }
  const Eigen::Vector2d line = AtA.ldlt().solve(Atz);
  mean_tilt /= static_cast<double>(roads.size());
  for (std::size_t j = 0; j < roads.size(); ++j) {
    (*corrections)[j].x() -= line.dot(Eigen::Vector2d(1.0, roads[j].distance_m));
    (*corrections)[j].tail<2>() -= mean_tilt;
  }
}

// The median |height difference| of the pairs' cells, the corrections applied.
double Spread(const std::vector<ScanRoad>& roads, const std::vector<PairCells>& pairs,
              const std::vector<Eigen::Vector3d>& corrections, std::size_t gap) {
  std::vector<double> differences;
  for (const PairCells& pair : pairs) {
    if (pair.m - pair.k != gap) continue;
    for (const CellEquation& cell : pair.cells) {
      const double predicted = Row(roads[pair.k], cell.point).dot(corrections[pair.k]) -
                               Row(roads[pair.m], cell.point).dot(corrections[pair.m]);
      differences.push_back(std::abs(cell.residual - predicted));
    }
  }
  return Median(differences);
}

}  // namespace

bool RoadLevellingOptions::Check() const {
  if (!(cell_m > 0 && min_range_m >= 0 && max_range_m > min_range_m && half_width_m > 0 &&
        band_m > 0 && min_points_per_cell >= 1 && min_common_cells >= 3 &&
        max_cell_residual_m > 0 && smoothness_m > 0 && bend_m > 0 && smoothness_rad > 0 && prior_m > 0 &&
        prior_rad > 0 && min_gain > 0 && min_gain <= 1 && !gaps_scans.empty())) {
    return false;
  }
  return std::all_of(gaps_scans.begin(), gaps_scans.end(), [](int g) { return g >= 1; });
}

RoadLevellingReport LevelOnRoad(const Drive& drive, std::size_t lidar_index,
                                const RoadLevellingOptions& options,
                                const ProgressCallback& progress) {
  if (!options.Check()) throw std::invalid_argument("LevelOnRoad: invalid options");
  RoadLevellingReport report;
  report.lidar_index = lidar_index;
  std::vector<const ScanRecord*> records;
  for (const ScanRecord& s : drive.scans) {
    if (s.lidar_index == lidar_index && drive.trajectory.Covers(s.timestamp_s)) records.push_back(&s);
  }
  std::sort(records.begin(), records.end(), [](const ScanRecord* a, const ScanRecord* b) {
    return a->timestamp_s < b->timestamp_s;
  });
  std::vector<std::optional<ScanRoad>> read(records.size());
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, records.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k < range.end(); ++k) {
      read[k] = ReadScanRoad(drive, *records[k], options);
      ReportProgress(progress, "levelling on the road: reading scans", ++done, records.size());
    }
  });
  std::vector<ScanRoad> roads;
  for (std::optional<ScanRoad>& road : read) {
    if (road) roads.push_back(std::move(*road));
  }
  report.scans = roads.size();
  const std::size_t longest = static_cast<std::size_t>(
      *std::max_element(options.gaps_scans.begin(), options.gaps_scans.end()));
  if (roads.size() <= longest) {
    report.message = "too few scans with a road to level (" + std::to_string(roads.size()) + ")";
    return report;
  }
  std::vector<PairCells> pairs;
  for (std::size_t k = 0; k < roads.size(); ++k) {
    for (const int gap : options.gaps_scans) {
      const std::size_t m = k + static_cast<std::size_t>(gap);
      if (m < roads.size()) pairs.push_back(ComparePair(roads, k, m, options));
    }
  }
  report.pairs = pairs.size();
  report.pairs_used = static_cast<std::size_t>(std::count_if(
      pairs.begin(), pairs.end(), [](const PairCells& p) { return !p.cells.empty(); }));
  if (report.pairs_used < roads.size() / 2) {
    report.message = "too few scan pairs share their road (" + std::to_string(report.pairs_used) +
                     " of " + std::to_string(report.pairs) + ")";
    return report;
  }
  double cone_rad = 0.0;
  std::vector<Eigen::Vector3d> corrections = Solve(roads, pairs, options, &cone_rad);
  report.cone_deg = std::atan(cone_rad) * kRadToDegrees;
  if (corrections.empty()) {
    report.message = "the levelling's equations could not be solved";
    return report;
  }
  RemoveTrend(roads, &corrections);
  for (const ScanRoad& road : roads) report.times_s.push_back(road.time_s);
  double sum2 = 0.0;
  for (const Eigen::Vector3d& c : corrections) {
    sum2 += c.x() * c.x();
    report.max_height_m = std::max(report.max_height_m, std::abs(c.x()));
    report.max_tilt_deg = std::max(report.max_tilt_deg,
                                   kRadToDegrees * std::max(std::abs(c.y()), std::abs(c.z())));
  }
  report.rms_height_m = std::sqrt(sum2 / static_cast<double>(corrections.size()));
  report.spread_before_m =
      Spread(roads, pairs, std::vector<Eigen::Vector3d>(roads.size(), Eigen::Vector3d::Zero()),
             longest);
  report.spread_after_m = Spread(roads, pairs, corrections, longest);
  report.corrections = std::move(corrections);
  // A correction that takes out less than a tenth of the disagreement fits the scans' noise, not
  // the odometry's error (an exact odometry's road agrees to a couple of millimetres already).
  if (!(report.spread_after_m < options.min_gain * report.spread_before_m)) {
    report.message = "levelling would not make the scans' road agree much better (its spread " +
                     std::to_string(report.spread_before_m) + " m -> " +
                     std::to_string(report.spread_after_m) + " m); the odometry is kept";
    return report;
  }
  report.applied = true;
  return report;
}

Drive WithLevelledTrajectory(const Drive& drive, const RoadLevellingReport& report) {
  if (!report.applied || report.times_s.empty()) return drive;
  const Eigen::Isometry3d& T_vehicle_lidar = drive.lidars[report.lidar_index].T_vehicle_lidar;
  const auto correction_at = [&](double t) -> Eigen::Vector3d {
    const auto after = std::lower_bound(report.times_s.begin(), report.times_s.end(), t);
    if (after == report.times_s.begin()) return report.corrections.front();
    if (after == report.times_s.end()) return report.corrections.back();
    const auto j = static_cast<std::size_t>(after - report.times_s.begin());
    const double w = (t - report.times_s[j - 1]) / (report.times_s[j] - report.times_s[j - 1]);
    return (1.0 - w) * report.corrections[j - 1] + w * report.corrections[j];
  };
  std::vector<Eigen::Isometry3d> poses = drive.trajectory.poses();
  const std::vector<double>& times = drive.trajectory.times_s();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d c = correction_at(times[i]);
    const Eigen::Vector3d origin = (poses[i] * T_vehicle_lidar).translation();
    Eigen::Vector2d along = poses[i].linear().col(0).head<2>();
    if (along.norm() < 1e-6) continue;
    along.normalize();
    const Eigen::Vector2d across(-along.y(), along.x());
    const Eigen::Vector2d g = c.y() * along + c.z() * across;  // the height change's gradient
    const Eigen::Vector3d omega(g.y(), -g.x(), 0.0);           // (omega x v).z = g . v
    Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
    if (omega.norm() > 0.0) {
      turn.linear() = Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
    }
    turn.translation() = origin - turn.linear() * origin + Eigen::Vector3d(0.0, 0.0, c.x());
    poses[i] = turn * poses[i];
  }
  Drive levelled = drive;
  levelled.trajectory = drive.trajectory.WithPoses(std::move(poses));
  return levelled;
}

}  // namespace roadcalib
