// What the Calibrator can be told: the schedule, the stages, and the options of every module it
// runs (selection, map, road, costs, optimiser, renderer, sweeps).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "calib/cost/cost_function.h"
#include "calib/map/local_map.h"
#include "calib/map/road_points.h"
#include "calib/optim/minimizer.h"
#include "calib/stereo/stereo_analysis.h"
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
  // Uncertainty: the half-width at which f_sum has risen by this much above the optimum. The
  // default weights make a typical misalignment (1 px of edge distance, 0.01 of NID) worth
  // about 1; half of that. (A fraction of f_sum would depend on NID's large constant part.)
  double rise = 0.5;
  // How often a sweep sample lower than the optimum restarts the final level from it.
  int max_reoptimisations = 1;
  bool Check() const {
    return range_m > 0 && range_rad > 0 && steps_per_side > 0 && rise > 0 &&
           max_reoptimisations >= 0;
  }
};

// The self-checks of a calibration (calib/self_checks.h): the calibrations beyond the first that
// measure, without a ground truth, how far the result can be trusted (docs/verdict.md).
struct SelfCheckOptions {
  // Calibrations from different starts, the initial guess among them (1: none beyond it); the
  // lowest f_sum of those that converged is the result.
  int starts = 3;
  // The other starts: the initial guess moved by seeded offsets uniform within these per axis,
  // an initial guess's expected error (a measured mounting, a CAD drawing).
  double start_offset_m = 0.1;
  double start_offset_deg = 1.0;
  bool stereo = true;  // the stereo partner calibrated on its own, where the drive has one
  bool split = true;   // every other image and the rest calibrated each
  // A check is not run when, judged by the first calibration's time, it would end more than this
  // after the calibration began; the verdict then cannot be usable.
  double time_budget_s = 1800.0;
  bool Check() const {
    return starts >= 1 && start_offset_m >= 0 && start_offset_deg >= 0 && time_budget_s >= 0;
  }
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
  // Then a grid over lateral offset and yaw, unblurred at half scale: the two trade off along a
  // long valley (a turn moves far paint sideways as a shift moves near paint), where the simplex
  // stalls, and repeated markings (the crosswalk) make the lateral cost periodic.
  bool lateral_grid = true;
  int lateral_grid_steps = 6;  // per side, over the minimizer's bounds on y and yaw (halved)
  PyramidLevel lateral_grid_level = {0.5, 0.0, 1};
  // After the pyramid, f_sum along the road (the vehicle's x) over the minimizer's whole x range
  // at this step, the other parameters held at the optimum: the lateral grid's counterpart for
  // the weakest axis. Transverse markings metres apart leave side minima along x that the simplex
  // does not leave (the basin experiment: starts more than 0.3 m off along x ended 0.3-1 m off
  // at f_sum 96-100, against 92.6 at the truth, all reporting converged). A sample lower than the
  // optimum by along_road_probe_drop starts the pyramid again from it, and its optimum is kept
  // when it is lower by the drop as well. The drop is the cost sweep's rise: less is within the
  // flatness that the uncertainty along x already reports (on the dashes-only drive the probe finds
  // samples 0.1-0.3 lower, and chasing them ended seeds 1 and 2 3.8 and 4.3 cm off, against 1.1
  // and 2.2 cm).
  bool along_road_probe = true;
  double along_road_probe_step_m = 0.05;
  double along_road_probe_drop = 0.5;
  PyramidLevel along_road_probe_level = {0.5, 0.0, 1};
  // After the final level, f_sum along the road over +-along_road_fit_range_m of the optimum
  // (along_road_fit_steps_per_side samples a side, the visible set held there, the other
  // parameters at the optimum), and a least-squares parabola through it. Where the parabola rises
  // by less than the significant rise (SweepOptions::rise) over that range, the position along the
  // road is poorly fixed, and x moves to the parabola's vertex: on a road whose only transverse
  // markings are dash ends, f_sum along x is a bowl 0.2 deep over +-0.2 m whose bottom has bumps
  // of 0.05-0.08, and Nelder-Mead stops in whichever bump holds it (20 seeds of the dashes drive:
  // up to 4.7 cm off, median 1.6 cm; with the fit 1.6 cm and 0.8 cm, README). Where the curve
  // rises steeply (2.6 or more over the range on the default drive) Nelder-Mead's optimum stands:
  // there the vertex of the V-shaped curve lies a centimetre ahead of its tip (its 20 runs would
  // end up to 1.5 cm off along x, median 0.8 cm, against 1.2 and 0.3 cm).
  // A vertex outside the window's central half centres another window on it (FitAlongRoad).
  bool along_road_fit = true;
  double along_road_fit_range_m = 0.2;
  int along_road_fit_steps_per_side = 20;
  int along_road_fit_windows = 3;
  // Coarse to fine: blurred quarter-scale renders first, then half and full scale. The full
  // scale level halves the rotation error of a half-scale finish (0.05 against 0.1 degree on the
  // simulated drive): paint edges are a pixel or two wide at half scale.
  std::vector<PyramidLevel> schedule = {{0.25, 1.0, 250}, {0.5, 0.0, 200}, {1.0, 0.0, 120}};
  // Nelder-Mead's simplex collapses in narrow valleys: each level restarts it from its best point
  // until a restart no longer lowers f_sum by this fraction (at most max_restarts times).
  int max_restarts = 3;
  double restart_improvement = 1e-3;
  // Only images with at least this much road mapped ahead of them can be chosen: the road an
  // image sees is mapped by the scans taken after it (min of this and the map window ahead).
  double min_path_ahead_m = 30.0;
  // The visible road points are found again when the estimate has moved this far since (the
  // margin covers about 4 degrees, or 0.4 m at the nearest road in view, and the road map hides
  // little of itself; the thresholds allow for all six parameters moving at once).
  int visibility_margin_px = 60;
  double visibility_refresh_m = 0.25;
  double visibility_refresh_rad = 0.035;
  // The visible set's ray cast runs at this many times the level's render scale (1 to 2). The
  // set holds the discs that rays through pixel centres hit first, so at one ray per render pixel
  // the pose where it was found is special: there each pixel draws the disc centred on it, a
  // little away the same discs fall between pixels. f_sum then depends on where the set was
  // found by more than its bumps: found 0.05 degree away in pitch, the lowest f_sum along pitch
  // moved by up to 0.04 degree, and the set's own pose stood 0.01-0.04 above its neighbours 0.01
  // degree away (the dash-ends drive, a throwaway probe at the truth). With 1.5 rays a pixel each
  // way, the lowest f_sum along roll, pitch and yaw stayed at the truth wherever the set was found
  // within 0.05 degree of it; 2 brought bumps of 0.1 back (README, "The visible set's ray cast").
  double visibility_oversampling = 1.5;
  // One parameter moving alone may go this far from where the visible set was found (the cost
  // curves); further, the set is found again as above.
  double visibility_hold_m = 0.3;
  double visibility_hold_rad = 3.0 * M_PI / 180.0;
  SplatOptions splat;
  // The road map's intensities stretched over the road alone (StretchIntensities, road_points.h):
  // these quantiles of its intensities become 0 and 1. Off: the map's own normalisation.
  bool stretch_road_intensity = false;
  double road_intensity_low = 0.01;
  double road_intensity_high = 0.995;
  // Ablation: render every evaluation by Embree ray casting (the reference, about 8x slower)
  // instead of the splat.
  bool ray_cast = false;
  SweepOptions sweep;
  SelfCheckOptions checks;
  bool Check() const;
};

struct StageTiming {
  std::string stage;
  double seconds = 0.0;
};

}  // namespace roadcalib
