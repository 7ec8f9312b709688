#include "calib/calibrator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "calib/optim/extrinsic_perturbation.h"
#include "calib/optim/parabola_fit.h"
#include "render/common/elapsed.h"

namespace roadcalib {
namespace {

// Takes one evaluation of a stage outside the minimiser's (the probe, the fit) into the trace.
using SampleRecord = std::function<void(const Vector6d&, const CostBreakdown&)>;

CalibrationResult Failed(CalibrationResult result, const std::string& message) {
  result.status = CalibrationResult::Status::kFailed;
  result.message = message;
  return result;
}

// Nelder-Mead (or the configured algorithm) from start, then fresh simplices at its optimum until
// one no longer lowers f_sum by options.restart_improvement (at most options.max_restarts).
MinimizerResult MinimizeWithRestarts(const std::function<double(const Vector6d&)>& f,
                                     const Vector6d& start, MinimizerOptions minimizer,
                                     int max_evaluations, const CalibrationOptions& options) {
  minimizer.max_evaluations = max_evaluations;
  MinimizerResult last = Minimize(f, start, minimizer);
  for (int restart = 0; restart < options.max_restarts; ++restart) {
    const double before = last.value;
    const int used = last.evaluations;
    minimizer.max_evaluations = std::max(20, max_evaluations / 2);
    MinimizerResult again = Minimize(f, last.x, minimizer);
    again.evaluations += used;
    const bool improved = again.value < before - options.restart_improvement * std::abs(before);
    if (again.value < last.value) last = std::move(again);
    if (!improved) {
      // A fresh simplex at the best point finds nothing better: a minimum, whether or not the
      // last run ended on NLopt's own tolerances or on its budget.
      if (!last.converged) {
        last.converged = true;
        last.termination = "converged: a restart from the optimum no longer lowers f_sum";
      }
      break;
    }
  }
  return last;
}

// The costs at the final level at delta, by an objective whose visible set is found there.
CostBreakdown CostsAt(const CalibrationProblem& problem, const CalibrationOptions& options,
                      const Eigen::Isometry3d& initial_T_cam_vehicle, const Vector6d& delta) {
  CalibrationObjective objective(problem, options.costs, options.schedule.back(), options);
  return objective.Evaluate(PerturbExtrinsic(initial_T_cam_vehicle, delta));
}

// Each image's alignment with the initial guess and with the result (ImageAlignment); where the
// costs render nothing (the plane alone, the geometry alone) each is left not Measured().
std::vector<ImageAlignment> MeasureAlignment(const CalibrationProblem& problem,
                                             const CalibrationOptions& options,
                                             const Eigen::Isometry3d& initial_T_cam_vehicle,
                                             const Eigen::Isometry3d& final_T_cam_vehicle) {
  CalibrationObjective objective(problem, options.costs, options.schedule.back(), options);
  std::vector<ImageAlignment> alignment;
  for (const bool final : {false, true}) {
    objective.Evaluate(final ? final_T_cam_vehicle : initial_T_cam_vehicle);
    const std::vector<RenderedView>& views = objective.views();
    const std::vector<CostLevelImage>& levels = objective.levels();
    alignment.resize(views.size());
    for (std::size_t k = 0; k < views.size() && k < levels.size(); ++k) {
      alignment[k].frame = levels[k].source ? levels[k].source->frame_index : 0;
      (final ? alignment[k].final : alignment[k].initial) =
          MeasurePaintDistance(views[k], levels[k], options.costs.edge);
    }
  }
  return alignment;
}

// The paper's Fig. 8 around delta: each parameter alone over +-range at the final level, into
// result->sweeps (replaced) and result->uncertainty: per axis, the mean half-width at which f_sum
// has risen by options.sweep.rise above the optimum. Returns f_sum at delta and sets *lowest to
// the lowest sample within the search bounds (delta itself when none is lower). A sample beyond
// the bounds is drawn but cannot restart the search, which is confined to them: an optimum on a
// bound (the paper's raw forms run there) has samples past it.
double SweepCosts(const CalibrationProblem& problem, const Eigen::Isometry3d& initial_T_cam_vehicle,
                  const Vector6d& delta, const CalibrationOptions& options,
                  const CalibrationCallbacks& callbacks, CalibrationResult* result,
                  Vector6d* lowest) {
  CalibrationObjective objective(problem, options.costs, options.schedule.back(), options);
  // Every sample moves one parameter from delta: one visible set, found at delta, serves the
  // whole sweep when its ranges are within visibility_hold_m and _rad (and the curves have no
  // steps where it would be found again).
  const Eigen::Isometry3d centre = PerturbExtrinsic(initial_T_cam_vehicle, delta);
  if (options.sweep.range_m <= options.visibility_hold_m &&
      options.sweep.range_rad <= options.visibility_hold_rad) {
    objective.HoldVisibilityAt(centre);
  }
  const int n = options.sweep.steps_per_side;
  const double f_best = objective.Evaluate(centre).total;
  double lowest_total = f_best;
  *lowest = delta;
  result->sweeps.clear();
  for (int axis = 0; axis < 6; ++axis) {
    CostSweep sweep;
    sweep.axis = axis;
    const double range = axis < 3 ? options.sweep.range_m : options.sweep.range_rad;
    for (int k = -n; k <= n; ++k) {
      Vector6d x = delta;
      x[axis] += range * k / n;
      const CostBreakdown costs = objective.Evaluate(PerturbExtrinsic(initial_T_cam_vehicle, x));
      sweep.offsets.push_back(range * k / n);
      sweep.total.push_back(costs.total);
      const bool within_bounds = (x - options.minimizer.lower).minCoeff() >= 0 &&
                                 (options.minimizer.upper - x).minCoeff() >= 0;
      if (k != 0 && within_bounds && costs.total < lowest_total) {
        lowest_total = costs.total;
        *lowest = x;
      }
      if (sweep.names.empty()) {
        for (const TermValue& term : costs.terms) sweep.names.push_back(term.name);
        sweep.terms.resize(costs.terms.size());
      }
      for (std::size_t t = 0; t < costs.terms.size(); ++t)
        sweep.terms[t].push_back(costs.terms[t].value);
    }
    // Each side: the first sample above f_best + rise, the crossing interpolated linearly from
    // the sample before it; the whole range when the curve never gets there.
    double width_sum = 0.0;
    for (int side : {-1, 1}) {
      double width = range;
      double below = 0.0;  // offset and rise of the last sample under the threshold
      double below_rise = 0.0;
      for (int k = 1; k <= n; ++k) {
        const double rise = sweep.total[static_cast<std::size_t>(n + side * k)] - f_best;
        const double offset = range * k / n;
        if (rise > options.sweep.rise) {
          width =
              below + (offset - below) * (options.sweep.rise - below_rise) / (rise - below_rise);
          break;
        }
        below = offset;
        below_rise = std::max(0.0, rise);
      }
      width_sum += width;
    }
    result->uncertainty[axis] = width_sum / 2.0;
    result->sweeps.push_back(std::move(sweep));
    ReportProgress(callbacks.progress, "sweeping the cost", static_cast<std::size_t>(axis + 1), 6);
  }
  return f_best;
}

// Why a search again (`stage`, "optimising again from ...") is not kept: it lowered f_sum by
// `gain` (negative: raised it), not more than `min_gain`.
std::string NotKeptNote(const std::string& stage, double gain, double min_gain) {
  char note[160];
  if (gain > 0.0) {
    std::snprintf(note, sizeof(note), " ended %.2f lower, not more than %.2f: not kept", gain,
                  min_gain);
  } else {
    std::snprintf(note, sizeof(note), " ended no lower (%.2f higher): not kept", -gain);
  }
  return stage + note;
}

// f_sum at options.along_road_probe_level over the minimizer's x range, every
// along_road_probe_step_m from delta, the other parameters held (CalibrationOptions::
// along_road_probe). Each sample goes to record. Returns whether one is lower than f_sum at delta
// by options.along_road_probe_drop, and sets *lowest to the lowest (delta when none is).
bool ProbeAlongRoad(const CalibrationProblem& problem,
                    const Eigen::Isometry3d& initial_T_cam_vehicle, const Vector6d& delta,
                    const CalibrationOptions& options, const SampleRecord& record,
                    Vector6d* lowest) {
  CalibrationObjective objective(problem, options.costs, options.along_road_probe_level, options);
  const CostBreakdown centre = objective.Evaluate(PerturbExtrinsic(initial_T_cam_vehicle, delta));
  record(delta, centre);
  double lowest_total = centre.total;
  *lowest = delta;
  // In order from the lower bound up, so that the visible set is found again only every
  // visibility_refresh_m rather than at every sample; a bound a whole number of steps away is
  // sampled despite rounding.
  const double step = options.along_road_probe_step_m;
  const auto first =
      static_cast<int>(std::ceil((options.minimizer.lower[0] - delta[0]) / step - 1e-9));
  const auto last =
      static_cast<int>(std::floor((options.minimizer.upper[0] - delta[0]) / step + 1e-9));
  for (int k = first; k <= last; ++k) {
    if (k == 0) continue;
    Vector6d x = delta;
    // A bound sampled despite rounding stays a bound: the search again starts there.
    x[0] = std::clamp(x[0] + step * k, options.minimizer.lower[0], options.minimizer.upper[0]);
    const CostBreakdown costs = objective.Evaluate(PerturbExtrinsic(initial_T_cam_vehicle, x));
    record(x, costs);
    if (costs.total < lowest_total) {
      lowest_total = costs.total;
      *lowest = x;
    }
  }
  return lowest_total < centre.total - options.along_road_probe_drop;
}

// The parabola through f_sum at the final level along x over +-along_road_fit_range_m of
// `middle`, in units of the range, each sample to record; *middle_total is f_sum at `middle`, as
// CostsAt finds it (the visible set is found there).
Parabola ParabolaAlongRoad(const CalibrationProblem& problem,
                           const Eigen::Isometry3d& initial_T_cam_vehicle, const Vector6d& middle,
                           const CalibrationOptions& options, const SampleRecord& record,
                           double* middle_total) {
  CalibrationObjective objective(problem, options.costs, options.schedule.back(), options);
  const double range = options.along_road_fit_range_m;
  if (range <= options.visibility_hold_m) {
    objective.HoldVisibilityAt(PerturbExtrinsic(initial_T_cam_vehicle, middle));
  }
  const int n = options.along_road_fit_steps_per_side;
  std::vector<double> offsets;
  std::vector<double> totals;
  for (int k = -n; k <= n; ++k) {
    Vector6d x = middle;
    x[0] += range * k / n;
    const CostBreakdown costs = objective.Evaluate(PerturbExtrinsic(initial_T_cam_vehicle, x));
    record(x, costs);
    offsets.push_back(static_cast<double>(k) / n);
    totals.push_back(costs.total);
  }
  *middle_total = totals[static_cast<std::size_t>(n)];
  return FitParabola(offsets, totals);
}

// The fit along the road (CalibrationOptions::along_road_fit) from delta. A window that holds one
// side of the bowl only has the parabola's vertex near its edge, past the bottom (on the dashes
// drive Nelder-Mead stopped 10 cm off in a side basin, and one window put x 8.8 cm past the
// truth): the window is centred again on the vertex until the vertex lies in its central half,
// along_road_fit_windows at most. When it moves x, x is delta[0] + shift_m.
AlongRoadFit FitAlongRoad(const CalibrationProblem& problem,
                          const Eigen::Isometry3d& initial_T_cam_vehicle, const Vector6d& delta,
                          const CalibrationOptions& options, const SampleRecord& record) {
  AlongRoadFit fit;
  fit.done = true;
  const double range = options.along_road_fit_range_m;
  Vector6d middle = delta;
  double optimum_total = 0.0;  // f_sum at delta, the first window's middle
  for (int window = 1; window <= options.along_road_fit_windows; ++window) {
    double middle_total = 0.0;
    const Parabola parabola =
        ParabolaAlongRoad(problem, initial_T_cam_vehicle, middle, options, record, &middle_total);
    if (window == 1) optimum_total = middle_total;
    fit.windows = window;
    fit.curvature = parabola.a / (range * range);
    fit.rise = parabola.a;
    if (!parabola.OpensUpwards() || parabola.a >= options.sweep.rise) break;
    const double vertex = parabola.Vertex();
    if (std::abs(vertex) <= 0.5) {
      const double x = middle[0] + vertex * range;
      if (x >= options.minimizer.lower[0] && x <= options.minimizer.upper[0]) {
        fit.moved = true;
        fit.shift_m = x - delta[0];
        fit.optimum_total = optimum_total;
      }
      break;
    }
    middle[0] += std::clamp(vertex, -1.0, 1.0) * range;
  }
  return fit;
}

// The lowest f_sum the search reached by the final level's costs: the fit along the road moves x
// from the simplex's optimum to the vertex of a bowl whose bumps may lie lower (started at the
// truth of the test suite's short drive, 0.07 higher), and the search lowered f_sum when its
// optimum did.
double SearchedTotal(const CalibrationResult& result) {
  const double total = result.final_costs.total;
  return result.along_road_fit.moved ? std::min(total, result.along_road_fit.optimum_total) : total;
}

// The termination's note of a fit along the road that moved x.
std::string AlongRoadFitNote(const AlongRoadFit& fit) {
  char note[160];
  std::snprintf(note, sizeof(note),
                "x moved %+.1f cm to the vertex of f_sum along the road, which rises %.2f over "
                "the fit's range",
                100.0 * fit.shift_m, fit.rise);
  return note;
}

}  // namespace

std::string TraceStageName(int level) {
  switch (level) {
    case kPlaneFirstLevel:
      return "plane first";
    case kLateralGridLevel:
      return "lateral grid";
    case kAlongRoadProbeLevel:
      return "probe along the road";
    case kAlongRoadFitLevel:
      return "fit along the road";
    default:
      return "level " + std::to_string(level + 1);
  }
}

std::string ToString(CalibrationResult::Status status) {
  switch (status) {
    case CalibrationResult::Status::kConverged:
      return "converged";
    case CalibrationResult::Status::kNotConverged:
      return "not converged";
    case CalibrationResult::Status::kFailed:
      return "failed";
  }
  return "unknown";
}

CalibrationResult Calibrate(const Drive& drive, const Eigen::Isometry3d& initial_T_cam_vehicle,
                            const CalibrationOptions& options,
                            const CalibrationCallbacks& callbacks) {
  if (!options.Check()) throw std::invalid_argument("Calibrate: invalid options");
  const CalibrationProblem problem(drive, options, callbacks.progress);
  return Calibrate(problem, initial_T_cam_vehicle, options, callbacks);
}

CalibrationResult Calibrate(const CalibrationProblem& problem,
                            const Eigen::Isometry3d& initial_T_cam_vehicle,
                            const CalibrationOptions& options,
                            const CalibrationCallbacks& callbacks) {
  if (!options.Check()) throw std::invalid_argument("Calibrate: invalid options");
  CalibrationResult result;
  result.initial_T_cam_vehicle = initial_T_cam_vehicle;
  result.T_cam_vehicle = initial_T_cam_vehicle;
  result.selection = problem.selection();
  result.frames = problem.frames();
  result.map_points = problem.map_points();
  result.marking_relief_m_per_intensity = problem.marking_relief_m_per_intensity();
  result.road_points = problem.road_map().size();
  result.timings = problem.timings();
  result.scan_registration = problem.scan_registration();
  result.road_levelling = problem.road_levelling();
  if (!problem.usable()) return Failed(result, problem.failure());

  // 3. Coarse to fine (eq. 11-12).
  auto start = SteadyClock::now();
  Vector6d delta = Vector6d::Zero();
  int evaluations = 0;
  MinimizerResult last;
  // Every evaluation goes into the trace and through the callback, tagged with its level.
  const auto record = [&](int level, const Vector6d& x, const CostBreakdown& costs) {
    const TraceEntry entry{level, ++evaluations, x, costs.total};
    result.trace.push_back(entry);
    if (callbacks.evaluation) callbacks.evaluation(entry, costs);
  };
  // f_sum of an objective as the minimiser sees it, each evaluation recorded.
  const auto recorded = [&](CalibrationObjective& objective, int level) {
    return [&, level](const Vector6d& x) {
      const CostBreakdown costs = objective.Evaluate(PerturbExtrinsic(initial_T_cam_vehicle, x));
      record(level, x, costs);
      return costs.total;
    };
  };
  if (options.plane_first && options.costs.use_plane) {
    // Height, roll and pitch against the stereo road plane (eq. 10) alone; x, y, yaw stay fixed.
    CostOptions plane_only = options.costs;
    plane_only.use_edge = plane_only.use_nid = plane_only.use_geometry = false;
    CalibrationObjective plane_objective(problem, plane_only, options.schedule.front(), options);
    MinimizerOptions minimizer = options.minimizer;
    minimizer.max_evaluations = options.plane_first_evaluations;
    for (int axis : {0, 1, 5}) minimizer.lower[axis] = minimizer.upper[axis] = 0.0;
    const MinimizerResult plane =
        Minimize(recorded(plane_objective, kPlaneFirstLevel), delta, minimizer);
    delta = plane.x;
  }
  if (options.lateral_grid) {
    CalibrationObjective objective(problem, options.costs, options.lateral_grid_level, options);
    const int n = options.lateral_grid_steps;
    const double y_range = 0.5 * options.minimizer.upper[1];
    const double yaw_range = 0.5 * options.minimizer.upper[5];
    Vector6d best = delta;
    double best_total = std::numeric_limits<double>::infinity();
    for (int i = -n; i <= n; ++i) {
      for (int j = -n; j <= n; ++j) {
        Vector6d x = delta;
        x[1] += y_range * i / n;
        x[5] += yaw_range * j / n;
        const CostBreakdown costs = objective.Evaluate(PerturbExtrinsic(initial_T_cam_vehicle, x));
        record(kLateralGridLevel, x, costs);
        if (costs.total < best_total) {
          best_total = costs.total;
          best = x;
        }
      }
    }
    delta = best;
  }
  // The levels from first_level on, from `from`; the last level's result, its x moved by the fit
  // along the road (*fit) when that is on.
  const auto record_fit = [&](const Vector6d& x, const CostBreakdown& costs) {
    record(kAlongRoadFitLevel, x, costs);
  };
  const auto pyramid = [&](Vector6d from, std::size_t first_level, AlongRoadFit* fit) {
    MinimizerResult level_result;
    for (std::size_t level_index = first_level; level_index < options.schedule.size();
         ++level_index) {
      CalibrationObjective objective(problem, options.costs, options.schedule[level_index],
                                     options);
      MinimizerOptions minimizer = options.minimizer;
      // Finer levels start near the coarser optimum: a first simplex half as large per level.
      minimizer.initial_step *= std::pow(0.5, static_cast<double>(level_index));
      level_result =
          MinimizeWithRestarts(recorded(objective, static_cast<int>(level_index)), from, minimizer,
                               options.schedule[level_index].max_evaluations, options);
      from = level_result.x;
    }
    *fit = AlongRoadFit{};
    if (options.along_road_fit) {
      ReportProgress(callbacks.progress, "fitting f_sum along the road", 0, 1);
      *fit = FitAlongRoad(problem, initial_T_cam_vehicle, level_result.x, options, record_fit);
      if (fit->moved) {
        level_result.x[0] += fit->shift_m;
        level_result.termination += "; " + AlongRoadFitNote(*fit);
      }
      ReportProgress(callbacks.progress, "fitting f_sum along the road", 1, 1);
    }
    return level_result;
  };
  // The search again from `from` (the levels from first_level on): kept, with its termination
  // noted as `why`, when its optimum is lower than the current one by more than `min_gain` by
  // the final level's costs (each found by an objective whose visible set is found at it).
  // A search that is not kept is noted too, with what it gained: otherwise only the trace would
  // show that the result is the first optimum after a second look (KITTI 0009). Returns whether
  // it was kept.
  CostBreakdown current;  // the final level's costs at delta
  const auto search_again = [&](const Vector6d& from, std::size_t first_level, double min_gain,
                                const std::string& stage, const std::string& why) {
    ReportProgress(callbacks.progress, stage, 0, 1);
    AlongRoadFit fit;
    MinimizerResult again = pyramid(from, first_level, &fit);
    ReportProgress(callbacks.progress, stage, 1, 1);
    const CostBreakdown after = CostsAt(problem, options, initial_T_cam_vehicle, again.x);
    if (!(after.total < current.total - min_gain)) {
      last.termination += "; " + NotKeptNote(stage, current.total - after.total, min_gain);
      return false;
    }
    last = std::move(again);
    last.termination += "; " + why;
    result.along_road_fit = fit;
    delta = last.x;
    current = after;
    return true;
  };
  result.initial_costs = CostsAt(problem, options, initial_T_cam_vehicle, Vector6d::Zero());
  last = pyramid(delta, 0, &result.along_road_fit);
  delta = last.x;
  current = CostsAt(problem, options, initial_T_cam_vehicle, delta);
  if (options.along_road_probe) {
    Vector6d lowest;
    const auto record_probe = [&](const Vector6d& x, const CostBreakdown& costs) {
      record(kAlongRoadProbeLevel, x, costs);
    };
    if (ProbeAlongRoad(problem, initial_T_cam_vehicle, delta, options, record_probe, &lowest)) {
      // A sample up to the whole bounds away: the whole coarse-to-fine search again, kept only
      // when its optimum is lower by the drop too. Where f_sum drifts along x with no minimum
      // (KITTI 0009, almost no markings), a gain of any size took the search to the x bound:
      // f_sum 0.17 lower, 0.38 m from KITTI's calibration against 0.20 m.
      search_again(lowest, 0, options.along_road_probe_drop,
                   "optimising again from a lower cost along the road",
                   "restarted from a lower cost along the road");
    }
  }
  result.timings.push_back({"optimisation", SecondsSince(start)});

  // 4. Cost curves around the optimum and the width of the basin per axis. A sample lower than
  // the optimum means Nelder-Mead stopped in a side basin (a weak axis, such as x on a road with
  // few transverse markings); the final level then starts again from the lowest sample, and the
  // lower of the two optima is kept and swept again.
  if (options.sweep.enabled) {
    start = SteadyClock::now();
    Vector6d lowest;
    for (int round = 0;; ++round) {
      const double centre =
          SweepCosts(problem, initial_T_cam_vehicle, delta, options, callbacks, &result, &lowest);
      // centre: f_sum at delta by the sweep's objective, whose visible set was found at delta.
      if (round == options.sweep.max_reoptimisations || lowest == delta ||
          !(CostsAt(problem, options, initial_T_cam_vehicle, lowest).total <
            centre - options.restart_improvement * std::abs(centre))) {
        break;
      }
      // A sample within the sweep's range: the final level again. (The whole search from there
      // ends farther off on the dashes-only drive, among the flat curve's bumps: seeds 1 and 2
      // 1.6 and 4.3 cm from the truth, against 1.1 and 2.2 cm.)
      if (!search_again(lowest, options.schedule.size() - 1, 0.0,
                        "optimising again from a lower cost-curve sample",
                        "restarted from a cost-curve sample lower than the first optimum")) {
        break;
      }
    }
    // The result is the lowest pose found: a sample of the last cost curves still lower than the
    // optimum by the restarts' margin, each by a visible set found at it, becomes the result (the
    // searches from it ended higher), and the curves are drawn around it. Lower by less is within
    // the cost's bumps; the verdict's optimum check reports it.
    if (lowest != delta) {
      const CostBreakdown at = CostsAt(problem, options, initial_T_cam_vehicle, lowest);
      if (at.total < current.total - options.restart_improvement * std::abs(current.total)) {
        delta = lowest;
        current = at;
        last.termination += "; moved to a cost-curve sample lower than the optimum";
        SweepCosts(problem, initial_T_cam_vehicle, delta, options, callbacks, &result, &lowest);
      }
    }
    result.timings.push_back({"cost curves", SecondsSince(start)});
  }
  result.evaluations = evaluations;
  result.termination = last.termination;
  result.delta = delta;
  result.T_cam_vehicle = PerturbExtrinsic(initial_T_cam_vehicle, delta);
  result.final_costs = current;

  // Never worse than the start by the calibration's own cost: where the search's optimum costs
  // more than the initial guess (a flat or biased cost on a real road can lead the simplex, the
  // fit along the road or a restart uphill by a little), the initial guess is the result.
  const bool worse_than_start = result.final_costs.total > result.initial_costs.total;
  if (worse_than_start) {
    char note[200];
    std::snprintf(note, sizeof(note),
                  "the initial guess is kept: the search's optimum (f_sum %.4f) costs more than "
                  "the initial guess (%.4f)",
                  result.final_costs.total, result.initial_costs.total);
    result.termination = note;
    delta = Vector6d::Zero();
    result.delta = delta;
    result.T_cam_vehicle = initial_T_cam_vehicle;
    result.final_costs = result.initial_costs;
  }

  result.alignment =
      MeasureAlignment(problem, options, initial_T_cam_vehicle, result.T_cam_vehicle);

  // Verdict.
  const Vector6d margin =
      (options.minimizer.upper - delta).cwiseMin(delta - options.minimizer.lower);
  if (worse_than_start) {
    result.status = CalibrationResult::Status::kNotConverged;
    result.message = "no pose the search found costs less than the initial guess, which is kept";
  } else if (!last.converged) {
    result.status = CalibrationResult::Status::kNotConverged;
    result.message = "the optimiser did not converge (" + last.termination + ")";
  } else if (margin.minCoeff() < 1e-3) {
    result.status = CalibrationResult::Status::kNotConverged;
    result.message = "the optimum lies on the search bounds: the initial guess may be too far off";
  } else if (!(SearchedTotal(result) < result.initial_costs.total)) {
    result.status = CalibrationResult::Status::kNotConverged;
    result.message = "the cost did not decrease from the initial guess";
  } else {
    result.status = CalibrationResult::Status::kConverged;
    if (result.selection.few_markings) {
      result.message = "few road markings in the chosen images: " + result.selection.message;
    }
  }
  // One account of how the search ended: where the optimiser's own tolerances were met but the
  // result is not a converged one (on the bounds, no lower cost), the termination says so first.
  if (result.status == CalibrationResult::Status::kNotConverged && last.converged &&
      !worse_than_start) {
    result.termination = "not converged: " + result.message + " (the simplex stopped: " +
                         result.termination + ")";
  }
  return result;
}

}  // namespace roadcalib
