#include "calib/app/options_file.h"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <vector>

#include "calib/io/input_error.h"
#include "calib/io/yaml_field.h"

namespace roadcalib::app {
namespace {

// One key of a section and what it sets. A section's known keys are the keys of its table, so
// a key cannot be accepted without being applied, nor applied without being accepted.
struct Setting {
  std::string key;
  std::function<void(const YamlField&)> apply;
};

// Rejects keys not in the table, then applies the present ones in table order (a preset first,
// so that the single fields after it refine it).
void ApplySection(const YamlField& section, const std::vector<Setting>& settings) {
  std::vector<std::string> keys;
  for (const Setting& setting : settings) keys.push_back(setting.key);
  section.ExpectOnlyKeys(keys);
  for (const Setting& setting : settings) {
    if (section.Has(setting.key)) setting.apply(section[setting.key]);
  }
}

double PositiveNumber(const YamlField& f) {
  const double value = f.Number();
  if (!(value > 0)) f.Fail("expected a number above 0");
  return value;
}

double NonNegativeNumber(const YamlField& f) {
  const double value = f.Number();
  if (!(value >= 0)) f.Fail("expected a number of 0 or more");
  return value;
}

// A number from `low` to `high` (a bound no drive needs beyond, so that a typo is an error and not
// a search over kilometres).
double NumberFromTo(const YamlField& f, double low, double high, const std::string& unit) {
  const double value = f.Number();
  if (!(value >= low && value <= high)) {
    f.Fail("expected a number from " + fmt::format("{:g}", low) + " to " + fmt::format("{:g}", high) +
           unit);
  }
  return value;
}

// A search bound: above 0 and at most `high`.
double PositiveBound(const YamlField& f, double high, const std::string& unit) {
  const double value = f.Number();
  if (!(value > 0 && value <= high)) f.Fail("expected a number above 0 and at most " + fmt::format("{:g}", high) + unit);
  return value;
}

// A cost term's weight: terms are summed, so one weight far above the others (1e308) leaves the
// sum nothing but that term, and overflows.
double Weight(const YamlField& f) {
  const double value = f.Number();
  if (!(value >= 0 && value <= kMaxCostWeight)) f.Fail("expected a weight from 0 to 1e6");
  return value;
}

std::vector<Setting> CostSettings(CostOptions* costs) {
  return {
      {"preset",
       [costs](const YamlField& f) {
         const std::string preset = f.Text();
         if (preset == "paper") {
           *costs = CostOptions::Paper();
         } else if (preset != "default") {
           f.Fail("expected default or paper");
         }
       }},
      {"k_edge", [costs](const YamlField& f) { costs->k_edge = Weight(f); }},
      {"k_nid", [costs](const YamlField& f) { costs->k_nid = Weight(f); }},
      {"k_plane", [costs](const YamlField& f) { costs->k_plane = Weight(f); }},
      {"use_edge", [costs](const YamlField& f) { costs->use_edge = f.Flag(); }},
      {"use_nid", [costs](const YamlField& f) { costs->use_nid = f.Flag(); }},
      {"use_plane", [costs](const YamlField& f) { costs->use_plane = f.Flag(); }},
      {"use_geometry", [costs](const YamlField& f) { costs->use_geometry = f.Flag(); }},
      {"k_geometry", [costs](const YamlField& f) { costs->k_geometry = Weight(f); }},
      {"use_travel", [costs](const YamlField& f) { costs->use_travel = f.Flag(); }},
      {"k_travel", [costs](const YamlField& f) { costs->k_travel = Weight(f); }},
      {"travel_truncation_deg",
       [costs](const YamlField& f) { costs->travel.truncation_deg = f.Number(); }},
      {"travel_frame_gap",
       [costs](const YamlField& f) { costs->travel.motion.frame_gap = f.WholeNumber(1); }},
      {"travel_frame_step",
       [costs](const YamlField& f) { costs->travel.motion.frame_step = f.WholeNumber(1); }},
      {"geometry_truncation_m",
       [costs](const YamlField& f) { costs->geometry.truncation_m = f.Number(); }},
      {"geometry_max_depth_m",
       [costs](const YamlField& f) { costs->geometry.points.max_depth_m = f.Number(); }},
      {"geometry_max_height_m",
       [costs](const YamlField& f) { costs->geometry.points.max_height_m = f.Number(); }},
      {"edge_border_px", [costs](const YamlField& f) { costs->edge.border_px = f.WholeNumber(0); }},
      {"edge_gap_close_px",
       [costs](const YamlField& f) { costs->edge.gap_close_px = f.WholeNumber(0); }},
      {"nid_smoothed_render",
       [costs](const YamlField& f) { costs->nid.smoothed_render = f.Flag(); }},
      {"edges",
       [costs](const YamlField& f) {
         const auto edges = EdgesFromString(f.Text());
         if (!edges) f.Fail("expected gradient, canny or paint");
         costs->edge.edges = *edges;
       }},
      // The paper's raw edge sum (false) against the mean distance per LiDAR edge (eq. 8).
      {"edge_normalise", [costs](const YamlField& f) { costs->edge.normalise = f.Flag(); }},
      {"camera_marking_edges",
       [costs](const YamlField& f) { costs->edge.camera_marking_edges = f.Flag(); }},
      {"plane_form",
       [costs](const YamlField& f) {
         const auto form = PlaneFormFromString(f.Text());
         if (!form) f.Fail("expected huber, absolute or signed_sum");
         costs->plane.form = *form;
       }},
  };
}

// +-bound on the three axes from `first` (0: translation, 3: rotation).
void SetBounds(double bound, int first, MinimizerOptions* minimizer) {
  for (int axis = first; axis < first + 3; ++axis) {
    minimizer->lower[axis] = -bound;
    minimizer->upper[axis] = bound;
  }
}

std::vector<Setting> OptimizerSettings(CalibrationOptions* options) {
  return {
      {"algorithm", [options](const YamlField& f) { options->minimizer.algorithm = f.Text(); }},
      {"max_evaluations_per_level",
       [options](const YamlField& f) {
         const int n = f.WholeNumber(1);
         for (PyramidLevel& level : options->schedule) level.max_evaluations = n;
       }},
      {"restarts_from_cost_curves",
       [options](const YamlField& f) { options->sweep.max_reoptimisations = f.WholeNumber(0); }},
      {"along_road_probe", [options](const YamlField& f) { options->along_road_probe = f.Flag(); }},
      {"along_road_fit", [options](const YamlField& f) { options->along_road_fit = f.Flag(); }},
      // The rise of f_sum that counts as a misalignment: the uncertainty's threshold, the
      // probe's drop and the fit along the road's flatness (SweepOptions::rise, which the fit
      // reads too, and along_road_probe_drop), both 0.5 in the default
      // weights' scale. Other weights or the paper's raw forms rescale f_sum (the paper
      // preset's is thousands of times larger, where 0.5 makes every uncertainty 0), and this
      // rescales the two with it.
      {"significant_rise",
       [options](const YamlField& f) {
         const double rise = PositiveNumber(f);
         options->sweep.rise = rise;
         options->along_road_probe_drop = rise;
       }},
      // Symmetric bounds on the perturbation of the initial guess, for a guess farther off than
      // the defaults allow (0.6 m and 6 degrees per axis).
      {"translation_bound_m",
       [options](const YamlField& f) { SetBounds(PositiveBound(f, 10.0, " m"), 0, &options->minimizer); }},
      {"rotation_bound_deg",
       [options](const YamlField& f) {
         SetBounds(PositiveBound(f, 90.0, " deg") * M_PI / 180.0, 3, &options->minimizer);
       }},
  };
}

std::vector<Setting> MapSettings(CalibrationOptions* options) {
  return {
      {"disc_radius_factor",
       [options](const YamlField& f) { options->map.discs.radius_factor = PositiveNumber(f); }},
      {"keep_marking_relief",
       [options](const YamlField& f) { options->map.discs.keep_marking_relief = f.Flag(); }},
      {"min_path_ahead_m",
       [options](const YamlField& f) { options->min_path_ahead_m = NumberFromTo(f, 0.0, 1000.0, " m"); }},
      {"stretch_road_intensity",
       [options](const YamlField& f) { options->stretch_road_intensity = f.Flag(); }},
      {"remove_moving_objects",
       [options](const YamlField& f) { options->map.free_space.enabled = f.Flag(); }},
      {"normalise_laser_gains",
       [options](const YamlField& f) { options->map.laser_gain.enabled = f.Flag(); }},
      {"register_scans",
       [options](const YamlField& f) { options->map.registration.enabled = f.Flag(); }},
      {"level_on_road",
       [options](const YamlField& f) { options->map.levelling.enabled = f.Flag(); }},
      {"register_scans_heading",
       [options](const YamlField& f) { options->map.registration.correct_heading = f.Flag(); }},
      {"intensity_radius_m",
       [options](const YamlField& f) {
         const double radius = f.Number();
         if (!(radius >= 0.0 && radius <= 0.5)) f.Fail("expected a radius from 0 to 0.5 m");
         options->map.intensity_radius_m = radius;
       }},
  };
}

std::vector<Setting> RenderSettings(CalibrationOptions* options) {
  return {{"blend", [options](const YamlField& f) { options->splat.blend = f.Flag(); }},
          {"ray_cast", [options](const YamlField& f) { options->ray_cast = f.Flag(); }},
          {"visibility_oversampling", [options](const YamlField& f) {
             const double oversampling = f.Number();
             if (!(oversampling >= 1.0 && oversampling <= 2.0))
               f.Fail("expected a number from 1 to 2");
             options->visibility_oversampling = oversampling;
           }}};
}

// The self-checks (calib/self_checks.h).
std::vector<Setting> CheckSettings(SelfCheckOptions* checks) {
  return {{"starts",
           [checks](const YamlField& f) {
             checks->starts = f.WholeNumber(1);
             if (checks->starts > 100) f.Fail("expected a whole number from 1 to 100");
           }},
          {"start_offset_m",
           [checks](const YamlField& f) { checks->start_offset_m = NumberFromTo(f, 0.0, 10.0, " m"); }},
          {"start_offset_deg",
           [checks](const YamlField& f) { checks->start_offset_deg = NumberFromTo(f, 0.0, 90.0, " deg"); }},
          {"stereo", [checks](const YamlField& f) { checks->stereo = f.Flag(); }},
          {"split", [checks](const YamlField& f) { checks->split = f.Flag(); }},
          {"time_budget_s", [checks](const YamlField& f) { checks->time_budget_s = NonNegativeNumber(f); }}};
}

}  // namespace

void ApplyOptionsFile(const std::string& file, CalibrationOptions* options) {
  const std::vector<Setting> top = {
      {"costs", [options](const YamlField& f) { ApplySection(f, CostSettings(&options->costs)); }},
      {"optimizer", [options](const YamlField& f) { ApplySection(f, OptimizerSettings(options)); }},
      {"map", [options](const YamlField& f) { ApplySection(f, MapSettings(options)); }},
      {"render", [options](const YamlField& f) { ApplySection(f, RenderSettings(options)); }},
      {"checks", [options](const YamlField& f) { ApplySection(f, CheckSettings(&options->checks)); }},
      {"images",
       [options](const YamlField& f) { options->selection.choice.count = f.WholeNumber(1); }},
      {"random_selection",
       [options](const YamlField& f) { options->selection.choice.random = f.Flag(); }},
      {"road_mask_fill_holes",
       [options](const YamlField& f) {
         const double fraction = NonNegativeNumber(f);
         if (fraction >= 1.0) f.Fail("expected a fraction of the image below 1");
         options->selection.analysis.road.mask_fill_holes_fraction = fraction;
       }},
  };
  ApplySection(YamlField::Load(file), top);
  if (!options->costs.AnyWeightedTerm()) {
    throw InputError(file, "every cost term is off or weighted 0: there is nothing to minimise");
  }
  if (!options->Check()) throw InputError(file, "the options it sets are not valid together");
}

}  // namespace roadcalib::app
