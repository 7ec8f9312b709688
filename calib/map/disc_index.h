// The local map's surface, to measure distances to: its discs merged to one per voxel, their
// centres in a k-d tree, so that the distance from any point of the world to the nearest disc is
// found in microseconds. The LiDAR's side of the geometry cost
// (calib/cost/geometry_alignment_cost.h).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "render/map/point_map.h"

namespace roadcalib {

struct DiscIndexOptions {
  double voxel_m = 0.05;  // one disc (the voxel's discs merged) per voxel of this size
  bool Check() const { return voxel_m > 0.0; }
};

class DiscIndex {
 public:
  DiscIndex(const PointMap& map, const DiscIndexOptions& options);
  ~DiscIndex();
  DiscIndex(const DiscIndex&) = delete;
  DiscIndex& operator=(const DiscIndex&) = delete;

  // Distance from p (world) to the disc of the nearest voxel (to its centre when the map has no
  // normals), capped at `beyond`. Safe to call from several threads at once.
  double NearestDistance(const Eigen::Vector3f& p_world, double beyond) const;
  std::size_t size() const;

  struct Discs {  // one per voxel
    std::vector<Eigen::Vector3f> centres;
    std::vector<Eigen::Vector3f> normals;  // zero: no normal, a point
    std::vector<float> radii;
  };

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace roadcalib
