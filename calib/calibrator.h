// The Calibrator: one entry point from a drive and an initial guess to T_cam_vehicle.
//
// Recipe (Calibrate):
//   1. choose the informative images from stereo (road mask, vanishing point, utility, plane M)
//   2. accumulate the local map around them (eq. 1-3) and keep its road points (region growing)
//   3. for each level of the coarse-to-fine schedule: prepare the images, find the road points
//      visible near the estimate, and minimise f_sum (eq. 11, 12) over a 6-D perturbation with
//      NLopt, rendering the road map by splat for every evaluation
//   4. sweep every parameter around the optimum: the cost curves and the uncertainty
// Problems with the input throw; a drive where calibration cannot work (no road, no usable image)
// or an optimisation that did not converge is a result that says so.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "calib/cost/cost_function.h"
#include "calib/io/drive.h"
#include "calib/map/local_map.h"
#include "calib/map/road_points.h"
#include "calib/optim/minimizer.h"
#include "calib/stereo/stereo_analysis.h"
#include "render/common/progress.h"
#include "render/splat_renderer.h"

namespace roadcalib {

struct PyramidLevel {
  double scale = 0.5;          // of the camera resolution
  double blur_sigma_px = 0.0;  // of both images, in level pixels
  int max_evaluations = 300;
};

struct SweepOptions {
  bool enabled = true;
  double range_m = 0.3;               // each translation swept over +-range
  double range_rad = 3.0 * M_PI / 180.0;
  int steps_per_side = 6;
  double rise = 0.02;  // uncertainty: half-width at which f_sum rises by this fraction
  bool Check() const { return range_m > 0 && range_rad > 0 && steps_per_side > 0 && rise > 0; }
};

struct CalibrationOptions {
  SelectionOptions selection;
  LocalMapOptions map;
  RoadPointOptions road;
  CostOptions costs;
  MinimizerOptions minimizer;
  // First the plane cost alone over height, roll and pitch, the axes a road plane fixes: it needs
  // no rendering, is smooth, and takes out half of the initial error before edges and NID look.
  bool plane_first = true;
  int plane_first_evaluations = 150;
  // Then a grid over lateral offset and yaw at the finest level: the two trade off along a long
  // valley (a turn moves far paint sideways as a shift moves near paint), where the simplex
  // stalls, and repeated markings (the crosswalk) make the lateral cost periodic.
  bool lateral_grid = true;
  int lateral_grid_steps = 6;  // per side, over the minimizer's bounds on y and yaw (halved)
  // Coarse to fine: blurred quarter-scale renders first, then half scale.
  std::vector<PyramidLevel> schedule = {{0.25, 1.0, 250}, {0.5, 0.0, 250}};
  // Nelder-Mead's simplex collapses in narrow valleys: each level restarts it from its best point
  // until a restart no longer lowers f_sum by this fraction (at most max_restarts times).
  int max_restarts = 3;
  double restart_improvement = 1e-3;
  // Only images with at least this much road mapped ahead of them can be chosen: the road an
  // image sees is mapped by the scans taken after it (min of this and the map window ahead).
  double min_path_ahead_m = 30.0;
  int visibility_margin_px = 60;
  double visibility_refresh_m = 0.1;   // the visible road points are found again when the
  double visibility_refresh_rad = 0.015;  // estimate has moved this far since
  SplatOptions splat;
  SweepOptions sweep;
  bool Check() const;
};

struct StageTiming {
  std::string stage;
  double seconds = 0.0;
};

struct TraceEntry {
  int level = 0;  // index into the schedule; -1 for the plane and lateral-grid stages
  int evaluation = 0;  // 1-based over the whole calibration
  Vector6d delta = Vector6d::Zero();
  double total = 0.0;
};

struct CostSweep {
  int axis = 0;                     // 0..5: x, y, z, roll, pitch, yaw (vehicle axes)
  std::vector<double> offsets;      // metres or radians from the optimum
  std::vector<double> total;        // f_sum
  std::vector<std::string> names;   // of the terms
  std::vector<std::vector<double>> terms;  // [term][offset], unweighted
};

struct CalibrationResult {
  enum class Status { kConverged, kNotConverged, kFailed };
  Status status = Status::kFailed;
  std::string message;  // why it failed or is doubtful; empty when converged cleanly

  Eigen::Isometry3d initial_T_cam_vehicle = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_cam_vehicle = Eigen::Isometry3d::Identity();
  Vector6d delta = Vector6d::Zero();  // from the initial guess, vehicle axes

  ImageSelection selection;
  std::vector<int> frames;  // the calibration's images (frame numbers)
  std::size_t map_points = 0;
  std::size_t road_points = 0;

  CostBreakdown initial_costs;  // at the finest level
  CostBreakdown final_costs;
  int evaluations = 0;
  std::string termination;
  std::vector<TraceEntry> trace;
  std::vector<StageTiming> timings;
  // Per axis: the distance from the optimum at which f_sum has risen by SweepOptions::rise (the
  // mean of both sides; the sweep's range when it never does: the axis is poorly constrained).
  Vector6d uncertainty = Vector6d::Zero();
  std::vector<CostSweep> sweeps;

  bool IsUsable() const { return status == Status::kConverged; }
};

std::string ToString(CalibrationResult::Status status);

struct CalibrationCallbacks {
  ProgressCallback progress;
  // Every cost evaluation of the optimiser: level, trace entry, costs.
  std::function<void(const TraceEntry&, const CostBreakdown&)> evaluation;
};

CalibrationResult Calibrate(const Drive& drive, const Eigen::Isometry3d& initial_T_cam_vehicle,
                            const CalibrationOptions& options,
                            const CalibrationCallbacks& callbacks = {});

}  // namespace roadcalib
