#include "calib/map/voxel_grid.h"

#include <stdexcept>
#include <unordered_map>

#include "calib/map/voxel_key.h"

namespace roadcalib {
namespace {

template <typename Value, typename Sum>
std::vector<Value> Means(const std::vector<Value>& values, const VoxelAssignment& assignment,
                         const Sum& zero) {
  if (values.size() != assignment.voxel_of.size()) {
    throw std::invalid_argument("VoxelMeans: one value per point of the assignment expected");
  }
  std::vector<Sum> sums(assignment.voxels, zero);
  std::vector<int> counts(assignment.voxels, 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if constexpr (std::is_same_v<Value, float>) {
      sums[assignment.voxel_of[i]] += values[i];
    } else {
      sums[assignment.voxel_of[i]] += values[i].template cast<double>();
    }
    ++counts[assignment.voxel_of[i]];
  }
  std::vector<Value> means(assignment.voxels);
  for (std::size_t k = 0; k < assignment.voxels; ++k) {
    if constexpr (std::is_same_v<Value, float>) {
      means[k] = static_cast<float>(sums[k] / counts[k]);
    } else {
      means[k] = (sums[k] / counts[k]).template cast<float>();
    }
  }
  return means;
}

}  // namespace

VoxelAssignment AssignVoxels(const std::vector<Eigen::Vector3f>& points, double voxel_m) {
  if (!(voxel_m > 0.0)) throw std::invalid_argument("AssignVoxels: the voxel size must be > 0");
  const auto inverse = static_cast<float>(1.0 / voxel_m);
  VoxelAssignment assignment;
  assignment.voxel_of.reserve(points.size());
  std::unordered_map<std::uint64_t, std::uint32_t> slot;
  for (const Eigen::Vector3f& p : points) {
    const auto [it, inserted] = slot.emplace(VoxelKey(VoxelCell(p, inverse)),
                                             static_cast<std::uint32_t>(assignment.voxels));
    if (inserted) ++assignment.voxels;
    assignment.voxel_of.push_back(it->second);
  }
  return assignment;
}

std::vector<Eigen::Vector3f> VoxelMeans(const std::vector<Eigen::Vector3f>& values,
                                        const VoxelAssignment& assignment) {
  return Means(values, assignment, Eigen::Vector3d::Zero().eval());
}

std::vector<float> VoxelMeans(const std::vector<float>& values, const VoxelAssignment& assignment) {
  return Means(values, assignment, 0.0);
}

}  // namespace roadcalib
