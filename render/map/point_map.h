// The accumulated LiDAR map (paper eq. 1-3) as oriented discs in the world frame: what both
// renderers draw. Built by calib/map; render/ only reads it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace roadcalib {

struct PointMap {
  std::vector<Eigen::Vector3f> points_world;   // disc centres, metres, frame world
  std::vector<Eigen::Vector3f> normals_world;  // unit disc normals
  std::vector<float> radius_m;                 // disc radii: about half the local point spacing
  std::vector<float> intensity;                // normalised LiDAR intensity, 0..1
  std::vector<std::uint8_t> lidar_index;       // which LiDAR each point came from
  // Each disc's height along its normal above the surface it was snapped to (a marking's
  // relief, calib/map/surface_discs.h), or empty when no relief was kept. The splat's depth
  // test measures depth on that surface, so a raised marking does not take its neighbours'
  // pixels.
  std::vector<float> relief_m;

  std::size_t size() const { return points_world.size(); }
  bool empty() const { return points_world.empty(); }
  void reserve(std::size_t count);
  // Appends one disc.
  void Add(const Eigen::Vector3f& point_world, const Eigen::Vector3f& normal_world, float radius,
           float intensity_value, std::uint8_t lidar);
  // Empty when every array has one entry per point (relief_m: or none) and normals are unit
  // length, else the problem.
  std::string Problem() const;
};

}  // namespace roadcalib
