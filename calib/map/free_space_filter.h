// Removes the points of moving things from an accumulated map: a point that another sweep sees
// through is not static.
//
// A car that follows the vehicle, passes it or comes the other way is scanned in many sweeps, each
// at another place; accumulated with the odometry its points form a trail along the road, floating
// above it, which the renderer's depth test keeps in front of the road the camera sees there. Each
// sweep is kept as its beams (a range image: per azimuth column, every return's elevation and
// range). A map point is tested against the other sweeps: the sweep's beam nearest below the
// point in the point's column (elevation at most max_gap_deg lower) tells whether the space under
// the point was empty at that sweep's time. If the beam went on past the point by more than the
// margin, the point is "seen through": nothing stood there then. Looking under the point, not at
// it, keeps the road: a beam below a point of the ground runs into the ground before it reaches
// the point, whatever the terrain, so no road point is ever seen through, even at grazing angles
// where beams beside the point run on for metres.
//
// The test runs per voxel (its centroid), and a voxel goes when enough sweeps see through it and
// no more see it where it is. A sweep sees through a voxel only when the beams of the columns
// beside it see through as well, and sees it there only when a beam's return lies at it: a mesh
// fence, a hedge or foliage stops some beams and lets others through in every sweep that looks at
// it, so some column always sees it there, while a moving car, or several one after another, is
// simply gone from the sweeps before and after it. Static things under which beams pass (a parked
// car's lower edge, a canopy) can go too; they are not road.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "calib/io/lidar_scan.h"
#include "calib/io/trajectory.h"
#include "render/common/progress.h"

namespace roadcalib {

struct FreeSpaceOptions {
  bool enabled = true;
  double voxel_m = 0.1;        // points are tested per voxel of this size, by its centroid
  double column_deg = 0.25;    // azimuth width of a range-image column
  double max_gap_deg = 0.7;    // the beam below may be this much lower than the point
  double margin_m = 0.4;       // a beam must run on past the point by max(margin_m, ...
  double margin_fraction = 0.03;  // ... margin_fraction * range) to see through it
  // A sweep sees a point there when a beam next to it returned within
  // there_radius_m + there_radius_fraction * range of it.
  double there_radius_m = 0.15;
  double there_radius_fraction = 0.005;
  // A sweep sees through a point only if the columns this many either side of it see through too.
  int neighbour_columns = 1;
  int min_free_votes = 2;      // sweeps that see through a voxel before it goes
  bool Check() const {
    return voxel_m > 0 && column_deg > 0 && column_deg <= 10 && max_gap_deg > 0 &&
           margin_m >= 0 && margin_fraction >= 0 && there_radius_m > 0 &&
           there_radius_fraction >= 0 && neighbour_columns >= 0 && min_free_votes >= 1;
  }
};

// One sweep's beams in its LiDAR frame, with the pose it had when it took each column.
class SweepBeams {
 public:
  enum class Look { kNoBeam, kSeenThrough, kSeenThere, kHidden };

  SweepBeams() = default;
  // scan: the points the map keeps of this sweep (LiDAR frame, with per-point times when known);
  // T_world_lidar_at(t) the LiDAR's pose at the scan's time plus t.
  template <typename PoseAt>
  SweepBeams(const LidarScan& scan, const std::vector<bool>& kept, const FreeSpaceOptions& options,
             const PoseAt& T_world_lidar_at);

  // What this sweep saw of the world point p.
  Look LookAt(const Eigen::Vector3f& p_world, const FreeSpaceOptions& options) const;
  const Eigen::Vector3f& origin_world() const { return origin_world_; }
  bool empty() const { return elevation_.empty(); }

 private:
  void Build(const LidarScan& scan, const std::vector<bool>& kept, const FreeSpaceOptions& options,
             const std::vector<Eigen::Isometry3f>& column_T_world_lidar);
  int Column(const Eigen::Vector3f& q) const;
  // What the beams of column c saw of q (this sweep's LiDAR frame).
  Look LookInColumn(int c, const Eigen::Vector3f& q, const FreeSpaceOptions& options) const;

  float column_per_rad_ = 0.0F;
  int columns_ = 0;
  Eigen::Vector3f origin_world_ = Eigen::Vector3f::Zero();
  Eigen::Isometry3f T_lidar_world_ = Eigen::Isometry3f::Identity();  // at the scan's timestamp
  std::vector<Eigen::Isometry3f> column_T_lidar_world_;  // per column, at its mean time
  std::vector<std::uint32_t> column_start_;              // columns_ + 1 offsets
  std::vector<float> elevation_;                         // radians, ascending within a column
  std::vector<float> range_;                             // metres
};

struct FreeSpaceStats {
  std::size_t voxels = 0;
  std::size_t voxels_removed = 0;
  std::size_t points_removed = 0;
};

// Marks in `keep` (one per point, all true on entry) the points to remove: those of voxels that
// at least min_free_votes sweeps see through and no fewer see there.
FreeSpaceStats FindTransientPoints(const std::vector<Eigen::Vector3f>& points_world,
                                   const std::vector<SweepBeams>& sweeps,
                                   const FreeSpaceOptions& options, double max_range_m,
                                   std::vector<bool>* keep,
                                   const ProgressCallback& progress = nullptr);

// ---- implementation of the template constructor ----

// The column times come from the points' own times: the mean of each column's.
template <typename PoseAt>
SweepBeams::SweepBeams(const LidarScan& scan, const std::vector<bool>& kept,
                       const FreeSpaceOptions& options, const PoseAt& T_world_lidar_at) {
  columns_ = static_cast<int>(std::lround(360.0 / options.column_deg));
  column_per_rad_ = static_cast<float>(columns_ / (2.0 * 3.14159265358979323846));
  const Eigen::Isometry3d T0 = T_world_lidar_at(0.0);
  origin_world_ = T0.translation().cast<float>();
  T_lidar_world_ = T0.inverse().cast<float>();
  std::vector<double> time_sum(static_cast<std::size_t>(columns_), 0.0);
  std::vector<int> count(static_cast<std::size_t>(columns_), 0);
  if (scan.HasPointTime()) {
    for (std::size_t i = 0; i < scan.size(); ++i) {
      if (!kept[i]) continue;
      const auto c = static_cast<std::size_t>(Column(scan.points_lidar[i]));
      time_sum[c] += scan.time_offset_s[i];
      ++count[c];
    }
  }
  std::vector<Eigen::Isometry3f> column_T(static_cast<std::size_t>(columns_), T0.cast<float>());
  for (std::size_t c = 0; c < column_T.size(); ++c) {
    if (count[c] > 0) column_T[c] = T_world_lidar_at(time_sum[c] / count[c]).template cast<float>();
  }
  Build(scan, kept, options, column_T);
}

}  // namespace roadcalib
