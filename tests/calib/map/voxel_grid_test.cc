// Points grouped by voxel, voxels in the order of their first point, and their means.
#include "calib/map/voxel_grid.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace roadcalib {
namespace {

TEST(VoxelGrid, GroupsPointsByVoxelInTheOrderTheyFirstAppear) {
  const std::vector<Eigen::Vector3f> points = {
      {0.05F, 0.05F, 0.05F}, {1.05F, 0.0F, 0.0F}, {0.07F, 0.03F, 0.01F}, {-0.05F, 0.0F, 0.0F}};
  const VoxelAssignment voxels = AssignVoxels(points, 0.1);
  ASSERT_EQ(voxels.voxels, 3U);
  EXPECT_EQ(voxels.voxel_of, (std::vector<std::uint32_t>{0, 1, 0, 2}));
  const std::vector<Eigen::Vector3f> means = VoxelMeans(points, voxels);
  ASSERT_EQ(means.size(), 3U);
  EXPECT_TRUE(means[0].isApprox(Eigen::Vector3f(0.06F, 0.04F, 0.03F)));
  EXPECT_TRUE(means[1].isApprox(points[1]));
  EXPECT_TRUE(means[2].isApprox(points[3]));  // -0.05 lies in the cell below 0
  const std::vector<float> intensity = VoxelMeans(std::vector<float>{1.0F, 5.0F, 3.0F, 7.0F}, voxels);
  EXPECT_EQ(intensity, (std::vector<float>{2.0F, 5.0F, 7.0F}));
}

TEST(VoxelGrid, RefusesAWrongSizeOrCountOfValues) {
  EXPECT_THROW(AssignVoxels({{0.0F, 0.0F, 0.0F}}, 0.0), std::invalid_argument);
  const VoxelAssignment voxels = AssignVoxels({{0.0F, 0.0F, 0.0F}}, 0.1);
  EXPECT_THROW(VoxelMeans(std::vector<float>{1.0F, 2.0F}, voxels), std::invalid_argument);
}

}  // namespace
}  // namespace roadcalib
