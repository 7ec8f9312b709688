#include "calib/map/road_points.h"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "calib/map/plane_fit.h"
#include "calib/map/voxel_key.h"

namespace roadcalib {
namespace {

struct PathSample {
  Eigen::Vector3d position;
  Eigen::Vector3d up;
};

// Whether a voxel lies under the path: horizontally near a pose and not far below it.
bool UnderPath(const Eigen::Vector3f& p, const std::vector<PathSample>& path,
               const RoadPointOptions& options) {
  for (const PathSample& sample : path) {
    const Eigen::Vector3d d = p.cast<double>() - sample.position;
    const double height = d.dot(sample.up);
    const double horizontal = (d - height * sample.up).norm();
    if (horizontal <= options.path_radius_m && height <= 0.5 &&
        height >= -options.max_depth_below_path_m) {
      return true;
    }
  }
  return false;
}

// Marks the road voxels within options.max_step_m of the surface the vehicle drives on: for each
// path sample (about a metre apart), the plane of the road voxels under the path within
// surface_window_m of it, refitted once on its own inliers; each voxel is judged by the plane of
// its nearest sample.
std::vector<std::uint8_t> OnDrivenSurface(const std::vector<Eigen::Vector3f>& voxels,
                                          const std::vector<PathSample>& path,
                                          const RoadPointOptions& options) {
  std::vector<int> nearest(voxels.size(), 0);
  std::vector<std::uint8_t> under(voxels.size(), 0);
  for (std::size_t k = 0; k < voxels.size(); ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Eigen::Vector3d d = voxels[k].cast<double>() - path[i].position;
      const double horizontal = (d - d.dot(path[i].up) * path[i].up).norm();
      if (horizontal < best) {
        best = horizontal;
        nearest[k] = static_cast<int>(i);
      }
    }
    under[k] = best <= options.path_radius_m;
  }
  const int window = std::max(1, static_cast<int>(std::lround(options.surface_window_m)));
  std::vector<std::vector<std::size_t>> by_sample(path.size());
  for (std::size_t k = 0; k < voxels.size(); ++k) by_sample[nearest[k]].push_back(k);
  std::vector<std::uint8_t> on(voxels.size(), 0);
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (by_sample[i].empty()) continue;
    std::vector<Eigen::Vector3d> support;
    const std::size_t from = i >= static_cast<std::size_t>(window) ? i - window : 0;
    const std::size_t to = std::min(path.size() - 1, i + window);
    for (std::size_t j = from; j <= to; ++j) {
      for (const std::size_t k : by_sample[j]) {
        if (under[k]) support.push_back(voxels[k].cast<double>());
      }
    }
    std::optional<FittedPlane> plane = FitPlane(support, path[i].up);
    if (!plane) continue;
    std::vector<Eigen::Vector3d> inliers;
    for (const auto& p : support) {
      if (std::abs(plane->normal.dot(p) + plane->d) <= options.max_step_m) inliers.push_back(p);
    }
    if (auto refit = FitPlane(inliers, path[i].up)) plane = refit;
    for (const std::size_t k : by_sample[i]) {
      on[k] = std::abs(plane->normal.dot(voxels[k].cast<double>()) + plane->d) <= options.max_step_m;
    }
  }
  return on;
}

}  // namespace

bool RoadPointOptions::Check() const {
  return voxel_m > 0 && normal_neighbours >= 3 && smoothness_deg > 0 && curvature > 0 &&
         min_region_voxels > 0 && max_tilt_deg > 0 && path_radius_m > 0 &&
         max_depth_below_path_m > 0 && surface_window_m > 0 && max_step_m > 0;
}

PointMap SubsetOf(const PointMap& map, const std::vector<std::uint32_t>& indices) {
  PointMap subset;
  subset.reserve(indices.size());
  for (const std::uint32_t i : indices) {
    subset.Add(map.points_world[i], map.normals_world[i], map.radius_m[i], map.intensity[i],
               map.lidar_index[i]);
    if (!map.relief_m.empty()) subset.relief_m.push_back(map.relief_m[i]);
  }
  return subset;
}

RoadPoints ExtractRoadPoints(const PointMap& map, const Trajectory& trajectory, double t0_s,
                             double t1_s, const RoadPointOptions& options) {
  if (!options.Check()) throw std::invalid_argument("ExtractRoadPoints: invalid options");
  RoadPoints result;
  if (map.empty()) {
    result.message = "the local map is empty";
    return result;
  }
  // 1. Voxel centres (our own grid, so that every map point knows its voxel).
  const float inverse = static_cast<float>(1.0 / options.voxel_m);
  std::unordered_map<std::uint64_t, int> voxel_of_key;
  std::vector<int> voxel_of_point(map.size());
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const auto [it, inserted] = voxel_of_key.emplace(
        VoxelKey(VoxelCell(map.points_world[i], inverse)), static_cast<int>(sums.size()));
    if (inserted) {
      sums.emplace_back(Eigen::Vector3d::Zero());
      counts.push_back(0);
    }
    sums[static_cast<std::size_t>(it->second)] += map.points_world[i].cast<double>();
    ++counts[static_cast<std::size_t>(it->second)];
    voxel_of_point[i] = it->second;
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize(sums.size());
  for (std::size_t k = 0; k < sums.size(); ++k) {
    const Eigen::Vector3d c = sums[k] / counts[k];
    (*cloud)[k] = pcl::PointXYZ(static_cast<float>(c.x()), static_cast<float>(c.y()),
                                static_cast<float>(c.z()));
  }

  // 2. Normals and curvature, 3. region growing (Rabbani et al. 2006).
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setSearchMethod(tree);
  estimation.setKSearch(options.normal_neighbours);
  estimation.compute(*normals);
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setMinClusterSize(options.min_region_voxels);
  growing.setMaxClusterSize(std::numeric_limits<int>::max());
  growing.setSearchMethod(tree);
  growing.setNumberOfNeighbours(options.normal_neighbours);
  growing.setInputCloud(cloud);
  growing.setInputNormals(normals);
  growing.setSmoothnessThreshold(static_cast<float>(options.smoothness_deg * M_PI / 180.0));
  growing.setCurvatureThreshold(static_cast<float>(options.curvature));
  std::vector<pcl::PointIndices> regions;
  growing.extract(regions);
  result.regions = static_cast<int>(regions.size());

  // 4. Keep the near-horizontal regions under the path.
  std::vector<PathSample> path;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const double t = trajectory.times_s()[i];
    if (t < t0_s || t > t1_s) continue;
    const Eigen::Isometry3d& T = trajectory.poses()[i];
    path.push_back({T.translation(), T.rotation().col(2)});
  }
  if (path.empty()) {
    result.message = "no poses in the map's time span";
    return result;
  }
  // Thin the path to about one sample a metre: UnderPath is linear in it.
  std::vector<PathSample> thinned{path.front()};
  for (const PathSample& s : path) {
    if ((s.position - thinned.back().position).norm() >= 1.0) thinned.push_back(s);
  }
  const double cos_tilt = std::cos(options.max_tilt_deg * M_PI / 180.0);
  std::vector<std::uint8_t> road_voxel(sums.size(), 0);
  for (const pcl::PointIndices& region : regions) {
    Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
    bool under_path = false;
    for (const int k : region.indices) {
      const pcl::Normal& n = (*normals)[static_cast<std::size_t>(k)];
      Eigen::Vector3d normal(n.normal_x, n.normal_y, n.normal_z);
      if (!normal.allFinite()) continue;
      if (normal.dot(thinned.front().up) < 0) normal = -normal;
      normal_sum += normal;
      if (!under_path) under_path = UnderPath((*cloud)[static_cast<std::size_t>(k)].getVector3fMap(), thinned, options);
    }
    if (!under_path || normal_sum.norm() == 0.0) continue;
    if (normal_sum.normalized().dot(thinned.front().up) < cos_tilt) continue;
    ++result.road_regions;
    for (const int k : region.indices) road_voxel[static_cast<std::size_t>(k)] = 1;
  }
  if (result.road_regions == 0) {
    result.message = "no large, near-horizontal region under the vehicle's path (" +
                     std::to_string(result.regions) + " regions found)";
    return result;
  }
  for (std::size_t i = 0; i < map.size(); ++i) {
    if (road_voxel[static_cast<std::size_t>(voxel_of_point[i])]) {
      result.map_indices.push_back(static_cast<std::uint32_t>(i));
    }
  }
  // 5. The plane cost's points: the road voxels on the driven surface.
  std::vector<Eigen::Vector3f> road_voxels;
  for (std::size_t k = 0; k < sums.size(); ++k) {
    if (road_voxel[k]) road_voxels.push_back((*cloud)[k].getVector3fMap());
  }
  const std::vector<std::uint8_t> on_surface = OnDrivenSurface(road_voxels, thinned, options);
  for (std::size_t k = 0; k < road_voxels.size(); ++k) {
    if (on_surface[k]) {
      result.voxels_world.push_back(road_voxels[k]);
    } else {
      ++result.off_surface_voxels;
    }
  }
  return result;
}

void StretchIntensities(double low_fraction, double high_fraction, PointMap* map) {
  if (map->intensity.size() < 2) return;
  std::vector<float> sorted = map->intensity;
  const auto at = [&](double fraction) {
    const auto k = static_cast<long>(fraction * static_cast<double>(sorted.size() - 1));
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    return sorted[static_cast<std::size_t>(k)];
  };
  const float low = at(low_fraction);
  const float high = at(high_fraction);
  if (!(high > low)) return;
  for (float& value : map->intensity) value = std::clamp((value - low) / (high - low), 0.0F, 1.0F);
}

}  // namespace roadcalib
