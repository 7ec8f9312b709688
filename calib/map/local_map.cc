#include "calib/map/local_map.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "calib/map/free_space_filter.h"
#include "calib/map/intensity_smoothing.h"
#include "calib/map/laser_gain.h"
#include "calib/map/sweep_poses.h"
#include "calib/map/voxel_grid.h"

namespace roadcalib {
namespace {

// One scan's points in the world frame (eq. 1-2: p_world = T_world_vehicle(t) T_vehicle_lidar p).
struct WorldPoints {
  std::vector<Eigen::Vector3f> points;
  std::vector<float> intensity;
  std::vector<std::uint16_t> laser;  // empty when the scan has no laser ids
  std::size_t read = 0;
  std::size_t outside_poses = 0;
  SweepBeams beams;  // for the free-space test; empty when it is off
};

WorldPoints AccumulateScan(const Drive& drive, const ScanRecord& record,
                           const LocalMapOptions& options) {
  const LidarScan scan = drive.LoadScan(record);
  const Trajectory& trajectory = drive.trajectory;
  const Eigen::Isometry3d T_vehicle_lidar = drive.lidars[record.lidar_index].T_vehicle_lidar;
  const bool deskew = options.deskew && scan.HasPointTime();
  WorldPoints out;
  out.read = scan.size();
  // Without de-skewing every point takes the pose at the scan's timestamp; a sweep that only
  // begins inside the poses (KITTI's first scan starts before the first OXTS sample) then has
  // none, and is left out whole.
  if (!deskew && !trajectory.Covers(record.timestamp_s)) {
    out.outside_poses = scan.size();
    return out;
  }
  const Eigen::Isometry3d T_world_lidar =
      deskew ? Eigen::Isometry3d::Identity()
             : trajectory.T_world_vehicle(record.timestamp_s) * T_vehicle_lidar;
  SweepPoses sweep_poses(trajectory, T_vehicle_lidar, record.timestamp_s);
  const float min_range2 = static_cast<float>(options.min_range_m * options.min_range_m);
  const float max_range2 = static_cast<float>(options.max_range_m * options.max_range_m);
  out.points.reserve(scan.size());
  out.intensity.reserve(scan.size());
  std::vector<bool> kept(scan.size(), false);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Eigen::Vector3f& p = scan.points_lidar[i];
    const float range2 = p.squaredNorm();
    if (range2 < min_range2 || range2 > max_range2) continue;
    const Eigen::Isometry3d* T = &T_world_lidar;
    if (deskew) {
      T = sweep_poses.At(scan.time_offset_s[i]);
      if (T == nullptr) {
        ++out.outside_poses;
        continue;
      }
    }
    out.points.push_back((*T * p.cast<double>()).cast<float>());
    out.intensity.push_back(scan.intensity[i]);
    if (scan.HasLaser()) out.laser.push_back(scan.laser[i]);
    kept[i] = true;
  }
  if (options.free_space.enabled) {
    // Times the poses do not reach take the nearest pose they do.
    const auto T_world_lidar_at = [&](double offset_s) {
      const double t = std::clamp(record.timestamp_s + offset_s, trajectory.StartTime(),
                                  trajectory.EndTime());
      return trajectory.T_world_vehicle(t) * T_vehicle_lidar;
    };
    out.beams = SweepBeams(scan, kept, options.free_space, T_world_lidar_at);
  }
  return out;
}

// Keeps the points (and their intensities and LiDARs) for which keep[i] is true, in order.
template <typename T>
void KeepWhere(const std::vector<bool>& keep, std::vector<T>* values) {
  if (values->empty()) return;
  std::size_t n = 0;
  for (std::size_t i = 0; i < values->size(); ++i) {
    if (keep[i]) (*values)[n++] = (*values)[i];
  }
  values->resize(n);
}

// The value below which `fraction` of the values lie.
float Percentile(std::vector<float> values, double fraction) {
  if (values.empty()) return 0.0F;
  const auto k = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

// One averaged point per voxel, in order of first appearance (deterministic).
void VoxelDownsample(double voxel_m, std::vector<Eigen::Vector3f>* points,
                     std::vector<float>* intensity, std::vector<std::uint8_t>* lidar) {
  const VoxelAssignment voxels = AssignVoxels(*points, voxel_m);
  std::vector<std::uint8_t> first_lidar(voxels.voxels);
  for (std::size_t i = points->size(); i-- > 0;) first_lidar[voxels.voxel_of[i]] = (*lidar)[i];
  *points = VoxelMeans(*points, voxels);
  *intensity = VoxelMeans(*intensity, voxels);
  *lidar = std::move(first_lidar);
}

}  // namespace

bool LocalMapOptions::Check() const {
  return window_behind_m >= 0 && window_ahead_m >= 0 && min_range_m >= 0 &&
         max_range_m > min_range_m && voxel_m >= 0 && discs.Check() && free_space.Check() &&
         laser_gain.Check() && registration.Check() && levelling.Check() &&
         intensity_radius_m >= 0;
}

LocalMap BuildLocalMap(const Drive& drive, const std::vector<double>& image_times_s,
                       const LocalMapOptions& options, const ProgressCallback& progress) {
  if (!options.Check()) throw std::invalid_argument("BuildLocalMap: invalid options");
  if (image_times_s.empty()) throw std::invalid_argument("BuildLocalMap: no image times");
  LocalMap result;

  // Which scans: those taken where the vehicle was within the window of some image.
  std::vector<std::pair<double, double>> windows;
  for (const double t : image_times_s) {
    const double s = drive.trajectory.DistanceAtM(t);
    windows.emplace_back(s - options.window_behind_m, s + options.window_ahead_m);
  }
  result.window_start_m = windows.front().first;
  result.window_end_m = windows.front().second;
  for (const auto& [start, end] : windows) {
    result.window_start_m = std::min(result.window_start_m, start);
    result.window_end_m = std::max(result.window_end_m, end);
  }
  std::vector<const ScanRecord*> scans;
  for (const ScanRecord& scan : drive.scans) {
    const double s = drive.trajectory.DistanceAtM(scan.timestamp_s);
    const bool inside = std::any_of(windows.begin(), windows.end(), [s](const auto& w) {
      return s >= w.first && s <= w.second;
    });
    if (inside) scans.push_back(&scan);
  }
  result.scans_used = scans.size();

  // Accumulate (eq. 1-3), in parallel, kept in scan order.
  std::vector<WorldPoints> per_scan(scans.size());
  std::atomic<std::size_t> done{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, scans.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t k = range.begin(); k < range.end(); ++k) {
      per_scan[k] = AccumulateScan(drive, *scans[k], options);
      ReportProgress(progress, "accumulating scans", ++done, scans.size());
    }
  });
  std::vector<Eigen::Vector3f> points;
  std::vector<float> intensity;
  std::vector<std::uint8_t> lidar;
  std::vector<std::uint16_t> laser;  // kept only while every scan has laser ids
  bool lasers_known = true;
  std::size_t total = 0;
  for (const WorldPoints& w : per_scan) total += w.points.size();
  points.reserve(total);
  intensity.reserve(total);
  lidar.reserve(total);
  for (const WorldPoints& w : per_scan) lasers_known = lasers_known && w.laser.size() == w.points.size();
  for (std::size_t k = 0; k < scans.size(); ++k) {
    WorldPoints& w = per_scan[k];
    if (lasers_known) laser.insert(laser.end(), w.laser.begin(), w.laser.end());
    result.points_read += w.read;
    result.points_outside_poses += w.outside_poses;
    points.insert(points.end(), w.points.begin(), w.points.end());
    intensity.insert(intensity.end(), w.intensity.begin(), w.intensity.end());
    lidar.insert(lidar.end(), w.points.size(), static_cast<std::uint8_t>(scans[k]->lidar_index));
    w.points = {};
    w.intensity = {};
    w.laser = {};
  }
  if (options.free_space.enabled) {
    std::vector<SweepBeams> sweeps;
    sweeps.reserve(per_scan.size());
    for (WorldPoints& w : per_scan) {
      if (!w.beams.empty()) sweeps.push_back(std::move(w.beams));
    }
    per_scan.clear();
    std::vector<bool> keep(points.size(), true);
    result.free_space = FindTransientPoints(points, sweeps, options.free_space, options.max_range_m,
                                            &keep, progress);
    KeepWhere(keep, &points);
    KeepWhere(keep, &intensity);
    KeepWhere(keep, &lidar);
    KeepWhere(keep, &laser);
  }

  // Each laser's gain and offset, from the road along the path the scans were taken on.
  std::vector<Eigen::Vector3f> path;
  for (const ScanRecord* scan : scans) {
    const double t = std::clamp(scan->timestamp_s, drive.trajectory.StartTime(), drive.trajectory.EndTime());
    path.push_back(drive.trajectory.T_world_vehicle(t).translation().cast<float>());
  }
  result.laser_gain = NormaliseLaserGains(options.laser_gain, points, lidar, laser, path, &intensity);
  laser = {};

  // Two LiDARs rarely agree on their intensity scale: map each one's 1st..99th percentile to 0..1.
  result.intensity_scales.assign(drive.lidars.size(), LidarIntensityScale{});
  if (options.normalise_intensity) {
    for (std::size_t l = 0; l < drive.lidars.size(); ++l) {
      std::vector<float> values;
      for (std::size_t i = 0; i < intensity.size(); ++i) {
        if (lidar[i] == l) values.push_back(intensity[i]);
      }
      LidarIntensityScale& scale = result.intensity_scales[l];
      scale.low = Percentile(values, 0.01);
      scale.high = Percentile(values, 0.99);
      if (!(scale.high > scale.low)) scale.high = scale.low + 1.0F;
    }
    for (std::size_t i = 0; i < intensity.size(); ++i) {
      const LidarIntensityScale& scale = result.intensity_scales[lidar[i]];
      intensity[i] = std::clamp((intensity[i] - scale.low) / (scale.high - scale.low), 0.0F, 1.0F);
    }
  }
  if (options.intensity_radius_m > 0.0) {
    ReportProgress(progress, "averaging intensities", 0, 1);
    SmoothIntensities(options.intensity_radius_m, points, &intensity);
  }
  if (options.voxel_m > 0.0) VoxelDownsample(options.voxel_m, &points, &intensity, &lidar);

  ReportProgress(progress, "estimating normals", 0, 1);
  std::vector<Eigen::Vector3f> normals;
  std::vector<float> radii;
  std::vector<float> relief;
  result.surface =
      EstimateSurfaceDiscs(options.discs, &points, &normals, &radii, &intensity, &relief);
  ReportProgress(progress, "estimating normals", 1, 1);
  result.points.points_world = std::move(points);
  result.points.normals_world = std::move(normals);
  result.points.radius_m = std::move(radii);
  result.points.intensity = std::move(intensity);
  result.points.lidar_index = std::move(lidar);
  result.points.relief_m = std::move(relief);
  return result;
}

}  // namespace roadcalib
