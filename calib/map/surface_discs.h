// Normals and disc radii for map points, from the shape of each point's neighbourhood.
//
// Points are binned into cubic cells; each cell's normal is the smallest principal axis of the
// points in it and its 26 neighbours (a local plane fit), and its radius follows from the point
// density on that plane: for n points spread over area A, the spacing is sqrt(A / n), with
// A = 12 sqrt(l1 l2) from the two in-plane variances (a uniform square of side L has variance
// L^2 / 12). PCL's k-nearest-neighbour NormalEstimation gives similar normals but takes about
// 25 s for 5M points on 2 cores (dependencies.md); this grid takes well under a second.
//
// The same plane fit also removes range noise: a point near a flat neighbourhood's plane is moved
// onto it along the normal. Without this, where coplanar discs overlap the renderer's depth test
// keeps the one that noise lifted towards the camera, so road texture is drawn from points a
// little nearer than the pixel's own ground point. On the simulated drive (2 cm range noise) that
// selection biased the minimum of both image costs by 1-2 cm in x and 0.02-0.03 deg in pitch and
// yaw; with noise-free scans the bias is gone, and with snapping it is too (README, accuracy).
//
// Snapping must not flatten the road markings, though: paint stands a few millimetres proud of
// the asphalt, and the camera sees its top. Flattened, a marking at distance D renders D t / h
// nearer than the camera sees it (t its thickness, h the camera's height), which pulls the image
// costs towards a lower camera. Within a neighbourhood a point's offset from the plane is its
// relief plus noise, and the relief is what its reflectivity says: offset = b (I - mean I) with
// one slope b for the drive, fitted by least squares over the flat neighbourhoods that face up.
// A snapped point keeps b (I - mean I) of its offset; a negative b (bright points lower, a range
// error of the LiDAR rather than paint) keeps none. On the simulator's 2 mm markings bright road
// points end 1.85 mm above dark ones, of the 2.03 mm the unsnapped map has (README). The
// renderer allows for the relief it keeps (PointMap::relief_m): a raised disc takes part in the
// splat's depth test on the surface beneath it, or paint would widen.
// On the three simulated drives of the accuracy experiment it takes the mean height error from
// -1.3..-1.9 mm to -0.6..-1.6 mm and the median rotation errors from 0.041-0.054 deg to
// 0.032-0.046 deg (README, accuracy). On KITTI the fitted slope is negative and nothing is kept.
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
  // Snapping onto the local plane: only where the neighbourhood is flat (its RMS distance from
  // the plane at most snap_max_rms_m, so curbs, poles and edges keep their shape) and only points
  // within snap_max_offset_m of it (a sidewalk point above a mostly-road neighbourhood stays).
  bool snap_to_plane = true;
  // With intensities (see above); off flattens the markings with the rest.
  bool keep_marking_relief = true;
  double snap_max_rms_m = 0.03;
  double snap_max_offset_m = 0.06;
  bool Check() const {
    return cell_m > 0 && radius_factor > 0 && min_radius_m > 0 && max_radius_m >= min_radius_m &&
           min_points >= 3 && snap_max_rms_m >= 0 && snap_max_offset_m >= 0;
  }
};

struct SurfaceDiscStats {
  std::size_t snapped = 0;  // points moved onto their plane
  // The slope b kept: metres of relief per unit of intensity (0 when no relief was kept, or
  // when the fit came out negative, bright surfaces lower than dark ones).
  double relief_m_per_intensity = 0.0;
};

// Fills normals (unit) and radii (metres), one per point, and with snap_to_plane moves the
// points of flat neighbourhoods onto their plane (in place), keeping the relief that their
// intensities (one per point, or null) explain. relief_m (or null) gets each point's kept
// relief along its normal, one per point, or is emptied when none was kept.
SurfaceDiscStats EstimateSurfaceDiscs(const SurfaceDiscOptions& options,
                                      std::vector<Eigen::Vector3f>* points,
                                      std::vector<Eigen::Vector3f>* normals,
                                      std::vector<float>* radii,
                                      const std::vector<float>* intensities = nullptr,
                                      std::vector<float>* relief_m = nullptr);

}  // namespace roadcalib
