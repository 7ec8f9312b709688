#include "calib/map/disc_index.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "calib/map/voxel_key.h"

namespace roadcalib {

struct DiscIndex::Tree {
  pcl::KdTreeFLANN<pcl::PointXYZ> kdtree;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  std::vector<Eigen::Vector3f> normals;  // per point of the cloud: its voxel's disc normal
  std::vector<float> radii;              // and how far the voxel's discs reach from its centre
};

namespace {

struct Voxel {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
  double radius = 0.0;
  int count = 0;
};

// One disc per occupied voxel: the mean of its discs' centres, their mean normal (oriented
// alike), and a radius that reaches as far as they do.
DiscIndex::Discs VoxelDiscs(const PointMap& map, double voxel_m) {
  const float inverse = static_cast<float>(1.0 / voxel_m);
  std::unordered_map<std::uint64_t, Voxel> voxels;
  voxels.reserve(map.size() / 4);
  const bool oriented = map.normals_world.size() == map.size() && map.radius_m.size() == map.size();
  for (std::size_t i = 0; i < map.size(); ++i) {
    Voxel& voxel = voxels[VoxelKey(VoxelCell(map.points_world[i], inverse))];
    voxel.sum += map.points_world[i].cast<double>();
    if (oriented) {
      Eigen::Vector3d n = map.normals_world[i].cast<double>();
      if (voxel.count > 0 && n.dot(voxel.normal_sum) < 0.0) n = -n;
      voxel.normal_sum += n;
      voxel.radius = std::max(voxel.radius, static_cast<double>(map.radius_m[i]));
    }
    ++voxel.count;
  }
  DiscIndex::Discs discs;
  for (const auto& [key, voxel] : voxels) {
    discs.centres.push_back((voxel.sum / voxel.count).cast<float>());
    // Without normals, or with discs that disagree, a point: distance is to the centre.
    const double length = voxel.normal_sum.norm();
    discs.normals.push_back(length > 0.5 * voxel.count
                                ? Eigen::Vector3f((voxel.normal_sum / length).cast<float>())
                                : Eigen::Vector3f::Zero());
    discs.radii.push_back(static_cast<float>(voxel.radius + 0.5 * voxel_m));
  }
  return discs;
}

}  // namespace

DiscIndex::DiscIndex(const PointMap& map, const DiscIndexOptions& options)
    : tree_(std::make_unique<Tree>()) {
  if (!options.Check()) throw std::invalid_argument("DiscIndex: invalid options");
  Discs discs = VoxelDiscs(map, options.voxel_m);
  tree_->cloud->resize(discs.centres.size());
  for (std::size_t i = 0; i < discs.centres.size(); ++i) {
    const Eigen::Vector3f& c = discs.centres[i];
    (*tree_->cloud)[i] = pcl::PointXYZ(c.x(), c.y(), c.z());
  }
  tree_->normals = std::move(discs.normals);
  tree_->radii = std::move(discs.radii);
  if (!tree_->cloud->empty()) tree_->kdtree.setInputCloud(tree_->cloud);
}

DiscIndex::~DiscIndex() = default;

std::size_t DiscIndex::size() const { return tree_->cloud->size(); }

double DiscIndex::NearestDistance(const Eigen::Vector3f& p_world, double beyond) const {
  if (tree_->cloud->empty()) return beyond;
  // One pair of buffers per thread: the search would allocate them at every call otherwise.
  thread_local std::vector<int> index(1);
  thread_local std::vector<float> squared(1);
  const pcl::PointXYZ query(p_world.x(), p_world.y(), p_world.z());
  if (tree_->kdtree.nearestKSearch(query, 1, index, squared) < 1) return beyond;
  const auto k = static_cast<std::size_t>(index[0]);
  const pcl::PointXYZ& c = (*tree_->cloud)[k];
  const Eigen::Vector3f offset = p_world - Eigen::Vector3f(c.x, c.y, c.z);
  const Eigen::Vector3f& n = tree_->normals[k];
  if (n.isZero()) return std::min(beyond, static_cast<double>(offset.norm()));
  // To the disc: along its normal, and beyond its rim across it. To the centre instead, the
  // distance would grow with the map's point spacing, which a LiDAR's beam pattern makes uneven
  // (dense along its rings, sparse between them), and points would be drawn to where it is dense.
  const float along = n.dot(offset);
  const float beyond_rim = std::max(0.0F, (offset - along * n).norm() - tree_->radii[k]);
  return std::min(beyond, std::hypot(static_cast<double>(along), static_cast<double>(beyond_rim)));
}

}  // namespace roadcalib
