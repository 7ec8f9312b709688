#include "calib/calibration_options.h"

namespace roadcalib {

namespace {

bool LevelValid(const PyramidLevel& level) {
  return level.scale > 0 && level.scale <= 1 && level.blur_sigma_px >= 0 &&
         level.max_evaluations > 0;
}

}  // namespace

bool CalibrationOptions::Check() const {
  if (schedule.empty() || !LevelValid(lateral_grid_level) || !LevelValid(along_road_probe_level)) {
    return false;
  }
  for (const PyramidLevel& level : schedule) {
    if (!LevelValid(level)) return false;
  }
  return max_restarts >= 0 && restart_improvement >= 0 && min_path_ahead_m >= 0 &&
         lateral_grid_steps > 0 && along_road_probe_step_m > 0 && along_road_fit_range_m > 0 &&
         along_road_fit_steps_per_side > 0 && along_road_fit_windows > 0 &&
         along_road_probe_drop >= 0 && plane_first_evaluations > 0 && selection.Check() &&
         map.Check() && road.Check() && costs.Check() && minimizer.Check() &&
         visibility_margin_px >= 0 && visibility_refresh_m > 0 && visibility_refresh_rad > 0 &&
         visibility_oversampling >= 1.0 && visibility_oversampling <= 2.0 &&
         visibility_hold_m >= 0 && visibility_hold_rad >= 0 && splat.Check() && sweep.Check() &&
         checks.Check();
}

}  // namespace roadcalib
