// The Calibrator: one entry point from a drive and an initial guess to T_cam_vehicle.
//
// Recipe (Calibrate):
//   1. choose the informative images from stereo (road mask, vanishing point, utility, plane M)
//   2. accumulate the local map around them (eq. 1-3) and keep its road points (region growing)
//   3. for each level of the coarse-to-fine schedule: prepare the images, find the road points
//      visible near the estimate, and minimise f_sum (eq. 11, 12) over a 6-D perturbation with
//      NLopt, rendering the road map by splat for every evaluation
//      (after the final level, x at the vertex of a parabola through f_sum along the road where
//      the curve is too flat for the simplex)
//   4. sweep every parameter around the optimum: the cost curves and the uncertainty
// Problems with the input throw; a drive where calibration cannot work (no road, no usable image)
// or an optimisation that did not converge is a result that says so.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calib/calibration_options.h"
#include "calib/calibration_problem.h"
#include "calib/cost/cost_function.h"
#include "calib/io/drive.h"
#include "calib/self_check_result.h"
#include "render/common/progress.h"

namespace roadcalib {

// TraceEntry::level of the evaluations outside the pyramid.
constexpr int kLateralGridLevel = -1;
constexpr int kAlongRoadProbeLevel = -2;
constexpr int kPlaneFirstLevel = -3;  // its total is f_plane alone (eq. 10), not f_sum
constexpr int kAlongRoadFitLevel = -4;

// "plane first", "lateral grid", "probe along the road", "fit along the road" or "level N"
// (1-based).
std::string TraceStageName(int level);

struct TraceEntry {
  int level = 0;       // index into the schedule, or one of the levels above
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

// The parabola through f_sum along the road after the final level (CalibrationOptions::
// along_road_fit), f = a s^2 + b s + c over the offset s from the optimum along x.
struct AlongRoadFit {
  bool done = false;   // the option was on and the search reached the final level
  bool moved = false;  // x moved to the vertex: the parabola opens upwards, rises by less than the
                       // significant rise over the range, and its vertex lies in the window's
                       // central half
  int windows = 0;     // windows sampled, each centred on the previous one's vertex
  double curvature = 0.0;      // a of the last window's parabola, f_sum per m^2
  double rise = 0.0;           // a range^2: how far it rises over the range
  double shift_m = 0.0;        // the vertex's offset from Nelder-Mead's optimum (0 when none)
  double optimum_total = 0.0;  // where it moved x: f_sum at Nelder-Mead's optimum, final level
};

// One chosen image's alignment in camera pixels (MeasurePaintDistance at the finest level), with
// the initial guess and with the result: what the report shows beside each overlay.
struct ImageAlignment {
  int frame = 0;
  PaintDistance initial;
  PaintDistance final;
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
  double marking_relief_m_per_intensity = 0.0;  // the map's snapping kept (SurfaceDiscStats)
  std::optional<ScanRegistrationReport> scan_registration;  // when the options asked for it
  std::optional<RoadLevellingReport> road_levelling;        // ... and this

  CostBreakdown initial_costs;  // at the finest level
  CostBreakdown final_costs;
  int evaluations = 0;
  std::string termination;
  std::vector<TraceEntry> trace;
  AlongRoadFit along_road_fit;  // of the search the result keeps
  std::vector<StageTiming> timings;
  // Per axis: the distance from the optimum at which f_sum has risen by SweepOptions::rise (the
  // mean of both sides; the sweep's range when it never does: the axis is poorly constrained).
  Vector6d uncertainty = Vector6d::Zero();
  std::vector<CostSweep> sweeps;
  std::vector<ImageAlignment> alignment;  // per chosen image, when the costs render
  // The self-checks' measurements (CalibrateWithChecks, calib/self_checks.h); none ran after a
  // plain Calibrate.
  SelfCheckResults checks;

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
// Steps 3 and 4 over a prepared problem (prepared with the same options): many calibrations of
// one drive from different starts share the selection and the map.
CalibrationResult Calibrate(const CalibrationProblem& problem,
                            const Eigen::Isometry3d& initial_T_cam_vehicle,
                            const CalibrationOptions& options,
                            const CalibrationCallbacks& callbacks = {});

}  // namespace roadcalib
