// Normals and disc radii for map points, from the shape of each point's neighbourhood.
//
// Points are binned into cubic cells; each cell's normal is the smallest principal axis of the
// points in it and its 26 neighbours (a local plane fit), and its radius follows from the point
// density on that plane: for n points spread over area A, the spacing is sqrt(A / n), with
// A = 12 sqrt(l1 l2) from the two in-plane variances (a uniform square of side L has variance
// L^2 / 12). PCL's k-nearest-neighbour NormalEstimation gives similar normals but takes about
// 25 s for 5M points on 2 cores (dependencies.md); this grid takes well under a second.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace roadcalib {

struct SurfaceDiscOptions {
  double cell_m = 0.4;             // cell edge
  double radius_factor = 0.75;     // radius = factor * spacing (> 1/sqrt 2 closes square gaps)
  double min_radius_m = 0.02;
  double max_radius_m = 0.25;
  int min_points = 5;              // fewer in the neighbourhood: normal up, radius max
  bool Check() const {
    return cell_m > 0 && radius_factor > 0 && min_radius_m > 0 && max_radius_m >= min_radius_m &&
           min_points >= 3;
  }
};

// Fills normals (unit) and radii (metres), one per point.
void EstimateSurfaceDiscs(const std::vector<Eigen::Vector3f>& points, const SurfaceDiscOptions& options,
                          std::vector<Eigen::Vector3f>* normals, std::vector<float>* radii);

}  // namespace roadcalib
