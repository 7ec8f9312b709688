#include "calib/calibrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "calib/optim/extrinsic_perturbation.h"

namespace roadcalib {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

CalibrationResult Failed(CalibrationResult result, const std::string& message) {
  result.status = CalibrationResult::Status::kFailed;
  result.message = message;
  return result;
}

}  // namespace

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
  result.road_points = problem.road_map().size();
  result.timings = problem.timings();
  if (!problem.usable()) return Failed(result, problem.failure());

  // 3. Coarse to fine (eq. 11-12).
  auto start = Clock::now();
  Vector6d delta = Vector6d::Zero();
  int evaluations = 0;
  MinimizerResult last;
  if (options.plane_first && options.costs.use_plane) {
    // Height, roll and pitch against the stereo road plane (eq. 10) alone; x, y, yaw stay fixed.
    CostOptions plane_only = options.costs;
    plane_only.use_edge = plane_only.use_nid = false;
    CalibrationObjective plane_objective(problem, plane_only, options.schedule.front(), options);
    MinimizerOptions minimizer = options.minimizer;
    minimizer.max_evaluations = options.plane_first_evaluations;
    for (int axis : {0, 1, 5}) minimizer.lower[axis] = minimizer.upper[axis] = 0.0;
    const MinimizerResult plane = Minimize(
        [&](const Vector6d& x) {
          const CostBreakdown costs =
              plane_objective.Evaluate(PerturbExtrinsic(initial_T_cam_vehicle, x));
          const TraceEntry entry{-1, ++evaluations, x, costs.total};
          result.trace.push_back(entry);
          if (callbacks.evaluation) callbacks.evaluation(entry, costs);
          return costs.total;
        },
        delta, minimizer);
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
        const TraceEntry entry{-1, ++evaluations, x, costs.total};
        result.trace.push_back(entry);
        if (callbacks.evaluation) callbacks.evaluation(entry, costs);
        if (costs.total < best_total) {
          best_total = costs.total;
          best = x;
        }
      }
    }
    delta = best;
  }
  for (std::size_t level_index = 0; level_index < options.schedule.size(); ++level_index) {
    const PyramidLevel& level = options.schedule[level_index];
    CalibrationObjective objective(problem, options.costs, level, options);
    MinimizerOptions minimizer = options.minimizer;
    minimizer.max_evaluations = level.max_evaluations;
    // Finer levels start near the coarser optimum: a first simplex half as large per level.
    minimizer.initial_step *= std::pow(0.5, static_cast<double>(level_index));
    const auto f = [&](const Vector6d& x) {
      const CostBreakdown costs = objective.Evaluate(PerturbExtrinsic(initial_T_cam_vehicle, x));
      const TraceEntry entry{static_cast<int>(level_index), ++evaluations, x, costs.total};
      result.trace.push_back(entry);
      if (callbacks.evaluation) callbacks.evaluation(entry, costs);
      return costs.total;
    };
    last = Minimize(f, delta, minimizer);
    for (int restart = 0; restart < options.max_restarts; ++restart) {
      const double before = last.value;
      const int used = last.evaluations;
      minimizer.max_evaluations = std::max(20, level.max_evaluations / 2);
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
    delta = last.x;
    if (level_index + 1 == options.schedule.size()) {
      result.initial_costs = objective.Evaluate(initial_T_cam_vehicle);
      result.final_costs = objective.Evaluate(PerturbExtrinsic(initial_T_cam_vehicle, delta));
    }
  }
  result.timings.push_back({"optimisation", Seconds(start)});
  result.evaluations = evaluations;
  result.termination = last.termination;
  result.delta = delta;
  result.T_cam_vehicle = PerturbExtrinsic(initial_T_cam_vehicle, delta);

  // 4. Cost curves around the optimum and the width of the basin per axis.
  if (options.sweep.enabled) {
    start = Clock::now();
    CalibrationObjective objective(problem, options.costs, options.schedule.back(), options);
    const int n = options.sweep.steps_per_side;
    const double f_best = result.final_costs.total;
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
        if (sweep.names.empty()) {
          for (const TermValue& term : costs.terms) sweep.names.push_back(term.name);
          sweep.terms.resize(costs.terms.size());
        }
        for (std::size_t t = 0; t < costs.terms.size(); ++t) sweep.terms[t].push_back(costs.terms[t].value);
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
            width = below + (offset - below) * (options.sweep.rise - below_rise) / (rise - below_rise);
            break;
          }
          below = offset;
          below_rise = std::max(0.0, rise);
        }
        width_sum += width;
      }
      result.uncertainty[axis] = width_sum / 2.0;
      result.sweeps.push_back(std::move(sweep));
      ReportProgress(callbacks.progress, "sweeping the cost", static_cast<std::size_t>(axis + 1), 6);
    }
    result.timings.push_back({"cost curves", Seconds(start)});
  }

  // Verdict.
  const Vector6d margin = (options.minimizer.upper - delta).cwiseMin(delta - options.minimizer.lower);
  if (!last.converged) {
    result.status = CalibrationResult::Status::kNotConverged;
    result.message = "the optimiser did not converge (" + last.termination + ")";
  } else if (margin.minCoeff() < 1e-3) {
    result.status = CalibrationResult::Status::kNotConverged;
    result.message = "the optimum lies on the search bounds: the initial guess may be too far off";
  } else if (!(result.final_costs.total < result.initial_costs.total)) {
    result.status = CalibrationResult::Status::kNotConverged;
    result.message = "the cost did not decrease from the initial guess";
  } else {
    result.status = CalibrationResult::Status::kConverged;
    if (result.selection.few_markings) {
      result.message = "few road markings in the chosen images: " + result.selection.message;
    }
  }
  return result;
}

}  // namespace roadcalib
