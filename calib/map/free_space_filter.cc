#include "calib/map/free_space_filter.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "calib/map/voxel_key.h"

namespace roadcalib {

int SweepBeams::Column(const Eigen::Vector3f& q) const {
  const float azimuth = std::atan2(q.y(), q.x());  // -pi..pi
  int c = static_cast<int>(std::floor((azimuth + static_cast<float>(M_PI)) * column_per_rad_));
  if (c < 0) c += columns_;
  if (c >= columns_) c -= columns_;
  return c;
}

void SweepBeams::Build(const LidarScan& scan, const std::vector<bool>& kept,
                       const FreeSpaceOptions& /*options*/,
                       const std::vector<Eigen::Isometry3f>& column_T_world_lidar) {
  struct Beam {
    int column;
    float elevation;
    float range;
  };
  std::vector<Beam> beams;
  beams.reserve(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!kept[i]) continue;
    const Eigen::Vector3f& q = scan.points_lidar[i];
    const float range = q.norm();
    if (!(range > 0.0F)) continue;
    beams.push_back({Column(q), std::asin(std::clamp(q.z() / range, -1.0F, 1.0F)), range});
  }
  std::sort(beams.begin(), beams.end(), [](const Beam& a, const Beam& b) {
    return a.column != b.column ? a.column < b.column : a.elevation < b.elevation;
  });
  column_start_.assign(static_cast<std::size_t>(columns_) + 1, 0);
  for (const Beam& b : beams) ++column_start_[static_cast<std::size_t>(b.column) + 1];
  std::partial_sum(column_start_.begin(), column_start_.end(), column_start_.begin());
  elevation_.resize(beams.size());
  range_.resize(beams.size());
  for (std::size_t k = 0; k < beams.size(); ++k) {
    elevation_[k] = beams[k].elevation;
    range_[k] = beams[k].range;
  }
  column_T_lidar_world_.resize(column_T_world_lidar.size());
  for (std::size_t c = 0; c < column_T_world_lidar.size(); ++c) {
    column_T_lidar_world_[c] = column_T_world_lidar[c].inverse();
  }
}

SweepBeams::Look SweepBeams::LookAt(const Eigen::Vector3f& p_world,
                                    const FreeSpaceOptions& options) const {
  if (elevation_.empty()) return Look::kNoBeam;
  // The column at the scan's timestamp pose, then again with the pose the sweep had there.
  const int c0 = Column(T_lidar_world_ * p_world);
  const Eigen::Vector3f q = column_T_lidar_world_[static_cast<std::size_t>(c0)] * p_world;
  const int c = Column(q);
  // The point's own column and its neighbours: space is free at this sweep only if every one of
  // them sees through it. A mesh fence or foliage lets a beam through here and stops the one
  // beside it, in every sweep; a moving car is not there at all once it has gone.
  Look look = Look::kNoBeam;
  for (int k = -options.neighbour_columns; k <= options.neighbour_columns; ++k) {
    const Look column_look = LookInColumn((c + k + columns_) % columns_, q, options);
    if (column_look == Look::kSeenThere) return Look::kSeenThere;
    if (column_look == Look::kHidden) look = Look::kHidden;
    if (column_look == Look::kSeenThrough && look == Look::kNoBeam) look = Look::kSeenThrough;
  }
  return look;
}

SweepBeams::Look SweepBeams::LookInColumn(int c, const Eigen::Vector3f& q,
                                          const FreeSpaceOptions& options) const {
  const auto begin = elevation_.begin() + column_start_[static_cast<std::size_t>(c)];
  const auto end = elevation_.begin() + column_start_[static_cast<std::size_t>(c) + 1];
  if (begin == end) return Look::kNoBeam;
  const float r = q.norm();
  if (!(r > 0.0F)) return Look::kNoBeam;
  const float elevation = std::asin(std::clamp(q.z() / r, -1.0F, 1.0F));
  // The highest beam at or below the point.
  const auto above = std::upper_bound(begin, end, elevation);
  if (above == begin) return Look::kNoBeam;
  const auto below = above - 1;
  const auto max_gap = static_cast<float>(options.max_gap_deg * M_PI / 180.0);
  if (elevation - *below > max_gap) return Look::kNoBeam;
  const float range = range_[static_cast<std::size_t>(below - elevation_.begin())];
  const float margin = std::max(static_cast<float>(options.margin_m),
                                static_cast<float>(options.margin_fraction) * r);
  if (range > r + margin) return Look::kSeenThrough;
  // Seen there: the return of a beam next to the point (below or above it) lies at the point. A
  // range test alone would count, for a point a little above the ground, the beams that meet
  // the ground just behind it, in every sweep for seconds, as if they had met the point.
  const float near = static_cast<float>(options.there_radius_m + options.there_radius_fraction * r);
  const float horizontal_range = r * std::cos(elevation);
  const auto returns_at_point = [&](std::vector<float>::const_iterator beam) {
    const float beam_range = range_[static_cast<std::size_t>(beam - elevation_.begin())];
    // The beam's return, in the point's azimuth (a column is narrower than the radius).
    const Eigen::Vector2f offset(beam_range * std::cos(*beam) - horizontal_range,
                                 beam_range * std::sin(*beam) - q.z());
    return offset.squaredNorm() <= near * near;
  };
  if (returns_at_point(below) ||
      (above != end && *above - elevation <= max_gap && returns_at_point(above))) {
    return Look::kSeenThere;
  }
  return Look::kHidden;
}

FreeSpaceStats FindTransientPoints(const std::vector<Eigen::Vector3f>& points_world,
                                   const std::vector<SweepBeams>& sweeps,
                                   const FreeSpaceOptions& options, double max_range_m,
                                   std::vector<bool>* keep, const ProgressCallback& progress) {
  FreeSpaceStats stats;
  // Voxels: each point's voxel id and each voxel's centroid.
  const auto inverse = static_cast<float>(1.0 / options.voxel_m);
  std::unordered_map<std::uint64_t, std::uint32_t> slot;
  slot.reserve(points_world.size() / 4);
  std::vector<std::uint32_t> voxel_of(points_world.size());
  std::vector<Eigen::Vector3f> sum;
  std::vector<std::uint32_t> count;
  for (std::size_t i = 0; i < points_world.size(); ++i) {
    const auto [it, inserted] = slot.emplace(VoxelKey(VoxelCell(points_world[i], inverse)),
                                             static_cast<std::uint32_t>(sum.size()));
    if (inserted) {
      sum.emplace_back(Eigen::Vector3f::Zero());
      count.push_back(0);
    }
    voxel_of[i] = it->second;
    sum[it->second] += points_world[i];
    ++count[it->second];
  }
  stats.voxels = sum.size();
  const auto reach2 = static_cast<float>((max_range_m + options.voxel_m) * (max_range_m + options.voxel_m));
  std::vector<std::uint8_t> transient(sum.size(), 0);
  std::atomic<std::size_t> done{0};
  constexpr std::size_t kChunk = 4096;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sum.size(), kChunk),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t v = range.begin(); v < range.end(); ++v) {
      const Eigen::Vector3f centroid = sum[v] / static_cast<float>(count[v]);
      int through = 0;
      int there = 0;
      for (const SweepBeams& sweep : sweeps) {
        if ((centroid - sweep.origin_world()).squaredNorm() > reach2) continue;
        switch (sweep.LookAt(centroid, options)) {
          case SweepBeams::Look::kSeenThrough: ++through; break;
          case SweepBeams::Look::kSeenThere: ++there; break;
          default: break;
        }
      }
      transient[v] = through >= options.min_free_votes && through >= there ? 1 : 0;
    }
    const std::size_t finished = done += range.size();
    ReportProgress(progress, "removing moving objects", finished, sum.size());
  });
  for (std::size_t v = 0; v < transient.size(); ++v) stats.voxels_removed += transient[v];
  for (std::size_t i = 0; i < points_world.size(); ++i) {
    if (transient[voxel_of[i]] != 0) {
      (*keep)[i] = false;
      ++stats.points_removed;
    }
  }
  return stats;
}

}  // namespace roadcalib
