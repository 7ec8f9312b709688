// Road points of the local map (paper section IV-B): the map is thinned on a voxel grid, PCL
// estimates normals and curvature and grows regions of smoothly varying normals (Rabbani et al.,
// the paper's citation), and the large, near-horizontal regions lying just under the vehicle's
// path are the road. Edge and NID costs render only these points.
// A region can grow across a low curb and take the sidewalk with it (on the simulator's straight
// scene, about a quarter of the road points are sidewalk, 15 cm up, since the map snaps flat
// neighbourhoods onto their planes and so smooths the curb for the normals). Rendered, that is only
// more texture; but the plane cost (eq. 10) compares heights, and there those voxels pulled the
// camera 2.8 cm up and 0.1 deg in pitch. So the plane cost measures only the voxels on the
// surface the vehicle drives on: within max_step_m of a plane fitted, every metre of the path,
// to the road voxels under it (path_radius_m across, surface_window_m along).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "calib/io/trajectory.h"
#include "render/map/point_map.h"

namespace roadcalib {

struct RoadPointOptions {
  double voxel_m = 0.15;           // grid the region growing runs on
  int normal_neighbours = 16;      // k of the normal estimation
  double smoothness_deg = 4.0;     // neighbours join a region when their normals differ less
  double curvature = 0.04;         // seeds and growth stop at larger curvature
  int min_region_voxels = 150;     // smaller regions are not road
  double max_tilt_deg = 12.0;      // region normal against the vehicle's up axis
  double path_radius_m = 2.5;      // a road region has voxels within this of the path ...
  double max_depth_below_path_m = 3.0;  // ... at most this far below the vehicle frame's origin
  double surface_window_m = 5.0;   // along the path, each side, for the driven-surface plane
  double max_step_m = 0.06;        // plane-cost voxels farther off that plane are left out
  bool Check() const;
};

struct RoadPoints {
  std::vector<std::uint32_t> map_indices;      // road points of the map, ascending
  std::vector<Eigen::Vector3f> voxels_world;   // centroids of the road voxels on the driven
                                               // surface (the plane cost's points)
  int off_surface_voxels = 0;                  // road voxels left out of voxels_world
  int regions = 0;                             // found by region growing
  int road_regions = 0;                        // kept as road
  std::string message;                         // why no road was found; empty otherwise
  bool empty() const { return map_indices.empty(); }
};

// The trajectory's samples between t0_s and t1_s give the path and its up axes.
RoadPoints ExtractRoadPoints(const PointMap& map, const Trajectory& trajectory, double t0_s,
                             double t1_s, const RoadPointOptions& options = {});

// Maps the intensities' low..high quantiles (fractions) to 0..1, clamped. The map's own
// normalisation spans everything its LiDARs saw, and vegetation and signs return far more than
// asphalt, so on a real road the asphalt and its paint share a small part of that range; over
// the road alone, the paint (the brightest few percent) reaches the top of it.
void StretchIntensities(double low_fraction, double high_fraction, PointMap* map);

// The map restricted to the given points (for example the road), in their order.
PointMap SubsetOf(const PointMap& map, const std::vector<std::uint32_t>& indices);

}  // namespace roadcalib
