#include "calib/map/surface_discs.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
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
  int count = 0;
};

}  // namespace

void EstimateSurfaceDiscs(const SurfaceDiscOptions& options, std::vector<Eigen::Vector3f>* points_io,
                          std::vector<Eigen::Vector3f>* normals, std::vector<float>* radii) {
  std::vector<Eigen::Vector3f>& points = *points_io;
  if (!options.Check()) throw std::invalid_argument("EstimateSurfaceDiscs: invalid options");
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
    ++m.count;
  }

  // Per cell: the plane of its 3x3x3 neighbourhood.
  struct Disc {
    Eigen::Vector3f normal;
    float radius;
    bool flat;                    // the neighbourhood passes the snapping test
    Eigen::Vector3d plane_point;  // its mean, relative to the cell's centre
  };
  std::unordered_map<std::uint64_t, Disc> discs;
  discs.reserve(cells.size());
  for (const auto& [key, centre] : cells) {
    const Eigen::Vector3i& cell = centre.cell;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();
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
          count += m.count;
        }
      }
    }
    Disc disc{Eigen::Vector3f::UnitZ(), static_cast<float>(options.max_radius_m), false,
              Eigen::Vector3d::Zero()};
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
    }
    discs.emplace(key, disc);
  }

  normals->resize(points.size());
  radii->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Disc& disc = discs.at(point_cell[i]);
    (*normals)[i] = disc.normal;
    (*radii)[i] = disc.radius;
    if (!options.snap_to_plane || !disc.flat) continue;
    const Moments& cell = cells.at(point_cell[i]);
    const Eigen::Vector3d normal = disc.normal.cast<double>();
    const double offset =
        normal.dot(points[i].cast<double>() - cell.origin - disc.plane_point);
    if (std::abs(offset) <= options.snap_max_offset_m) {
      points[i] = (points[i].cast<double>() - offset * normal).cast<float>();
    }
  }
}

}  // namespace roadcalib
