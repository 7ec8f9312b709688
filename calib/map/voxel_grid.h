// Points grouped by the voxel of a cubic grid they fall in, and each voxel's mean: the
// down-sampling that the map, the scans registered to each other and stereo's points share.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace roadcalib {

// Each point's voxel, the voxels numbered in the order their first point appears (deterministic
// for a given order of the points).
struct VoxelAssignment {
  std::vector<std::uint32_t> voxel_of;  // per point
  std::size_t voxels = 0;
};

VoxelAssignment AssignVoxels(const std::vector<Eigen::Vector3f>& points, double voxel_m);

// The mean of each voxel's values (summed in double), in the assignment's voxel order; `values`
// has one entry per point of the assignment.
std::vector<Eigen::Vector3f> VoxelMeans(const std::vector<Eigen::Vector3f>& values,
                                        const VoxelAssignment& assignment);
std::vector<float> VoxelMeans(const std::vector<float>& values, const VoxelAssignment& assignment);

}  // namespace roadcalib
