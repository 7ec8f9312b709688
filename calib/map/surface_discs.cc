#include "calib/map/surface_discs.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "calib/map/voxel_key.h"

namespace roadcalib {
namespace {

// First and second moments of the points in a cell, relative to the cell's centre so that large
// world coordinates cost no precision.
struct Moments {
  Eigen::Vector3i cell = Eigen::Vector3i::Zero();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the cell's centre
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();
  double sum_intensity = 0.0;
  int count = 0;
};

}  // namespace

SurfaceDiscStats EstimateSurfaceDiscs(const SurfaceDiscOptions& options,
                                      std::vector<Eigen::Vector3f>* points_io,
                                      std::vector<Eigen::Vector3f>* normals,
                                      std::vector<float>* radii,
                                      const std::vector<float>* intensities,
                                      std::vector<float>* relief_m) {
  std::vector<Eigen::Vector3f>& points = *points_io;
  if (relief_m) relief_m->clear();
  if (!options.Check()) throw std::invalid_argument("EstimateSurfaceDiscs: invalid options");
  if (intensities && intensities->size() != points.size()) {
    throw std::invalid_argument("EstimateSurfaceDiscs: one intensity per point needed");
  }
  const auto intensity = [&](std::size_t i) { return intensities ? (*intensities)[i] : 0.0; };
  const float inverse_cell = static_cast<float>(1.0 / options.cell_m);
  std::unordered_map<std::uint64_t, Moments> cells;
  cells.reserve(points.size() / 8 + 1);
  std::vector<std::uint64_t> point_cell(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3i cell = VoxelCell(points[i], inverse_cell);
    point_cell[i] = VoxelKey(cell);
    Moments& m = cells[point_cell[i]];
    if (m.count == 0) {
      m.cell = cell;
      m.origin = (cell.cast<double>() + Eigen::Vector3d::Constant(0.5)) * options.cell_m;
    }
    const Eigen::Vector3d d = points[i].cast<double>() - m.origin;
    m.sum += d;
    m.sum_outer += d * d.transpose();
    m.sum_intensity += intensity(i);
    ++m.count;
  }

  // Per cell: the plane of its 3x3x3 neighbourhood.
  struct Disc {
    Eigen::Vector3f normal;
    float radius;
    bool flat;                    // the neighbourhood passes the snapping test
    Eigen::Vector3d plane_point;  // its mean, relative to the cell's centre
    double mean_intensity;        // of the neighbourhood
  };
  std::unordered_map<std::uint64_t, Disc> discs;
  discs.reserve(cells.size());
  for (const auto& [key, centre] : cells) {
    const Eigen::Vector3i& cell = centre.cell;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();
    double sum_intensity = 0.0;
    int count = 0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto found = cells.find(VoxelKey(cell + Eigen::Vector3i(dx, dy, dz)));
          if (found == cells.end()) continue;
          const Moments& m = found->second;
          // Shift the neighbour's moments to this cell's origin.
          const Eigen::Vector3d shift = m.origin - centre.origin;
          sum += m.sum + m.count * shift;
          sum_outer += m.sum_outer + m.sum * shift.transpose() + shift * m.sum.transpose() +
                       m.count * shift * shift.transpose();
          sum_intensity += m.sum_intensity;
          count += m.count;
        }
      }
    }
    Disc disc{Eigen::Vector3f::UnitZ(), static_cast<float>(options.max_radius_m), false,
              Eigen::Vector3d::Zero(), 0.0};
    if (count >= options.min_points) {
      const Eigen::Vector3d mean = sum / count;
      const Eigen::Matrix3d covariance = sum_outer / count - mean * mean.transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
      const Eigen::Vector3d eigenvalues = solver.eigenvalues().cwiseMax(0.0);  // ascending
      disc.normal = solver.eigenvectors().col(0).cast<float>().normalized();
      const double area = 12.0 * std::sqrt(eigenvalues[1] * eigenvalues[2]);
      const double spacing = std::sqrt(area / count);
      disc.radius = static_cast<float>(
          std::clamp(options.radius_factor * spacing, options.min_radius_m, options.max_radius_m));
      disc.flat = std::sqrt(eigenvalues[0]) <= options.snap_max_rms_m;
      disc.plane_point = mean;
      disc.mean_intensity = sum_intensity / count;
    }
    discs.emplace(key, disc);
  }

  SurfaceDiscStats stats;
  const bool relief = intensities && options.keep_marking_relief;
  // Relief needs one side of the road to be up: the dominant direction of the flat
  // neighbourhoods' normals (whatever the world frame's axes), each normal turned towards it.
  // Neighbourhoods more than 30 deg off it (walls, slopes of parked cars) keep no relief.
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (relief) {
    Eigen::Matrix3d normal_scatter = Eigen::Matrix3d::Zero();
    for (const auto& [key, disc] : discs) {
      if (disc.flat) normal_scatter += disc.normal.cast<double>() * disc.normal.cast<double>().transpose();
    }
    up = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(normal_scatter).eigenvectors().col(2);
    if (up.z() < 0.0) up = -up;  // the world's z up where it can be: the sign of the reported
                                 // slope (the relief kept does not depend on it)
    for (auto& [key, disc] : discs) {
      if (disc.normal.cast<double>().dot(up) < 0.0) disc.normal = -disc.normal;
    }
  }
  const double min_up = std::cos(30.0 * M_PI / 180.0);
  normals->resize(points.size());
  radii->resize(points.size());
  std::vector<const Disc*> point_disc(points.size());  // stable: discs no longer changes
  for (std::size_t i = 0; i < points.size(); ++i) {
    point_disc[i] = &discs.at(point_cell[i]);
    (*normals)[i] = point_disc[i]->normal;
    (*radii)[i] = point_disc[i]->radius;
  }
  if (!options.snap_to_plane) return stats;

  // Each point's offset from its neighbourhood's plane, NaN where it is not snapped.
  std::vector<double> offsets(points.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Disc& disc = *point_disc[i];
    if (!disc.flat) continue;
    const double offset = disc.normal.cast<double>().dot(
        points[i].cast<double>() - cells.at(point_cell[i]).origin - disc.plane_point);
    if (std::abs(offset) <= options.snap_max_offset_m) offsets[i] = offset;
  }
  // A point's intensity against its neighbourhood's mean, 0 where no relief is kept.
  const auto contrast = [&](std::size_t i) {
    const Disc& disc = *point_disc[i];
    if (!relief || disc.normal.cast<double>().dot(up) < min_up) return 0.0;
    return intensity(i) - disc.mean_intensity;
  };
  // The relief slope b: least squares of offset = b (I - mean I) over the snapped points.
  if (relief) {
    double sum_oc = 0.0, sum_cc = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (std::isnan(offsets[i])) continue;
      sum_oc += offsets[i] * contrast(i);
      sum_cc += contrast(i) * contrast(i);
    }
    // Paint stands on the asphalt: a negative slope is the LiDAR's, not the road's (KITTI's
    // HDL-64E reads bright surfaces 2-6 mm low), and keeps nothing.
    if (sum_cc > 0.0) stats.relief_m_per_intensity = std::max(0.0, sum_oc / sum_cc);
  }
  std::vector<float>* kept_relief = stats.relief_m_per_intensity > 0.0 ? relief_m : nullptr;
  if (kept_relief) kept_relief->assign(points.size(), 0.0F);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (std::isnan(offsets[i])) continue;
    const double kept = stats.relief_m_per_intensity * contrast(i);
    points[i] = (points[i].cast<double>() - (offsets[i] - kept) * point_disc[i]->normal.cast<double>())
                    .cast<float>();
    if (kept_relief) (*kept_relief)[i] = static_cast<float>(kept);
    ++stats.snapped;
  }
  return stats;
}

}  // namespace roadcalib
