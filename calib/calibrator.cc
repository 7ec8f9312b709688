#include "calib/calibrator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "calib/optim/extrinsic_perturbation.h"
#include "render/disc_raycaster.h"
#include "render/visibility.h"

namespace roadcalib {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// f_sum of a candidate at one pyramid level: renders the road map into every image by splat
// (over the road points visible near the estimate) and sums the costs.
class LevelObjective {
 public:
  LevelObjective(const std::vector<CostImage>& images, const PinholeCamera& camera,
                 const PointMap& road_map, const DiscRaycaster& raycaster,
                 const CostFunction& cost, const PyramidLevel& level,
                 const CalibrationOptions& options)
      : camera_(&camera), road_map_(&road_map), raycaster_(&raycaster), cost_(&cost),
        options_(&options) {
    CostLevelOptions level_options;
    level_options.scale = level.scale;
    level_options.blur_sigma_px = level.blur_sigma_px;
    for (const CostImage& image : images) {
      levels_.push_back(PrepareCostLevel(image, camera, level_options));
      splats_.push_back(std::make_unique<SplatRenderer>(road_map, options.splat));
    }
  }

  CostBreakdown Evaluate(const Eigen::Isometry3d& T_cam_vehicle) {
    RefreshVisibilityIfFar(T_cam_vehicle);
    std::vector<RenderedView> views;
    views.reserve(levels_.size());
    for (std::size_t i = 0; i < levels_.size(); ++i) {
      RenderOptions render;
      render.scale = levels_[i].options.scale;
      render.region = levels_[i].render_region;
      views.push_back(splats_[i]->Render(*camera_, T_cam_vehicle * levels_[i].source->T_vehicle_world,
                                         render));
    }
    return cost_->Evaluate(levels_, views, T_cam_vehicle);
  }

 private:
  void RefreshVisibilityIfFar(const Eigen::Isometry3d& T_cam_vehicle) {
    if (visibility_pose_) {
      const Eigen::Isometry3d moved = visibility_pose_->inverse() * T_cam_vehicle;
      if (moved.translation().norm() < options_->visibility_refresh_m &&
          RotationAngle(moved) < options_->visibility_refresh_rad) {
        return;
      }
    }
    VisibilityOptions visibility;
    visibility.scale = levels_.front().options.scale;
    visibility.margin_px = options_->visibility_margin_px;
    for (std::size_t i = 0; i < levels_.size(); ++i) {
      splats_[i]->SetVisiblePoints(FindVisiblePoints(
          *raycaster_, *camera_, T_cam_vehicle * levels_[i].source->T_vehicle_world, visibility));
    }
    visibility_pose_ = T_cam_vehicle;
  }

  const PinholeCamera* camera_;
  const PointMap* road_map_;
  const DiscRaycaster* raycaster_;
  const CostFunction* cost_;
  const CalibrationOptions* options_;
  std::vector<CostLevelImage> levels_;
  std::vector<std::unique_ptr<SplatRenderer>> splats_;
  std::optional<Eigen::Isometry3d> visibility_pose_;
};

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

bool CalibrationOptions::Check() const {
  if (schedule.empty()) return false;
  for (const PyramidLevel& level : schedule) {
    if (!(level.scale > 0 && level.scale <= 1) || level.blur_sigma_px < 0 ||
        level.max_evaluations <= 0) {
      return false;
    }
  }
  return max_restarts >= 0 && restart_improvement >= 0 && min_path_ahead_m >= 0 &&
         lateral_grid_steps > 0 && plane_first_evaluations > 0 &&
         selection.Check() && map.Check() && road.Check() && costs.Check() &&
         minimizer.Check() && visibility_margin_px >= 0 && visibility_refresh_m > 0 &&
         visibility_refresh_rad > 0 && splat.Check() && sweep.Check();
}

CalibrationResult Calibrate(const Drive& drive, const Eigen::Isometry3d& initial_T_cam_vehicle,
                            const CalibrationOptions& options,
                            const CalibrationCallbacks& callbacks) {
  if (!options.Check()) throw std::invalid_argument("Calibrate: invalid options");
  CalibrationResult result;
  result.initial_T_cam_vehicle = initial_T_cam_vehicle;
  result.T_cam_vehicle = initial_T_cam_vehicle;

  // 1. Informative images (paper IV-A), among those with road mapped ahead of them.
  auto start = Clock::now();
  Drive candidates = drive;
  const double ahead = std::min(options.min_path_ahead_m, options.map.window_ahead_m);
  // The map ends with the last scan (KITTI's OXTS may run on well past it).
  double last_scan_s = drive.trajectory.StartTime();
  for (const ScanRecord& scan : drive.scans) last_scan_s = std::max(last_scan_s, scan.timestamp_s);
  const double end_m = drive.trajectory.DistanceAtM(std::min(last_scan_s, drive.trajectory.EndTime()));
  candidates.frames.clear();
  for (const StereoFrame& frame : drive.frames) {
    if (end_m - drive.trajectory.DistanceAtM(frame.timestamp_s) >= ahead) {
      candidates.frames.push_back(frame);
    }
  }
  if (candidates.frames.empty()) {
    return Failed(result, "the drive is too short: no image has " +
                              std::to_string(static_cast<int>(ahead)) +
                              " m of road scanned after it, which the map needs");
  }
  result.selection = SelectImages(candidates, options.selection, callbacks.progress);
  result.timings.push_back({"image selection", Seconds(start)});
  if (!result.selection.IsUsable()) {
    return Failed(result, "no usable image: " + (result.selection.message.empty()
                                                     ? std::string("no road or vanishing point found")
                                                     : result.selection.message));
  }
  start = Clock::now();
  std::vector<CostImage> images;
  std::vector<double> times;
  for (std::size_t k : result.selection.selected) {
    const ImageAnalysis& chosen = result.selection.images[k];
    const StereoFrame* frame = nullptr;
    for (const StereoFrame& f : drive.frames) {
      if (f.frame_index == chosen.frame_index) frame = &f;
    }
    StereoImages stereo;
    const ImageAnalysis analysis = AnalyseImage(drive, *frame, options.selection.analysis, &stereo);
    CostImage image;
    image.frame_index = frame->frame_index;
    image.T_vehicle_world = drive.trajectory.T_world_vehicle(frame->timestamp_s).inverse();
    image.grey = stereo.image;
    image.road_mask = stereo.road_mask;
    if (analysis.plane.found) image.plane = RoadPlaneModel{analysis.plane.normal, analysis.plane.distance_m};
    images.push_back(std::move(image));
    times.push_back(frame->timestamp_s);
    result.frames.push_back(frame->frame_index);
    ReportProgress(callbacks.progress, "preparing images", images.size(),
                   result.selection.selected.size());
  }
  result.timings.push_back({"image preparation", Seconds(start)});

  // 2. The local map and its road (paper III-B, IV-B).
  start = Clock::now();
  const LocalMap map = BuildLocalMap(drive, times, options.map, callbacks.progress);
  result.map_points = map.points.size();
  result.timings.push_back({"local map", Seconds(start)});
  start = Clock::now();
  ReportProgress(callbacks.progress, "finding road points", 0, 1);
  const RoadPoints road = ExtractRoadPoints(map.points, drive.trajectory,
                                            drive.trajectory.StartTime(), drive.trajectory.EndTime(),
                                            options.road);
  ReportProgress(callbacks.progress, "finding road points", 1, 1);
  result.timings.push_back({"road points", Seconds(start)});
  if (road.empty()) return Failed(result, "no road in the local map: " + road.message);
  result.road_points = road.map_indices.size();
  const PointMap road_map = SubsetOf(map.points, road.map_indices);
  const EmbreeDevice device;
  const DiscRaycaster raycaster(device, road_map);
  const CostFunction cost(options.costs, road.voxels_world);

  // 3. Coarse to fine (eq. 11-12).
  start = Clock::now();
  Vector6d delta = Vector6d::Zero();
  int evaluations = 0;
  MinimizerResult last;
  if (options.plane_first && options.costs.use_plane) {
    // Height, roll and pitch against the stereo road plane (eq. 10) alone; x, y, yaw stay fixed.
    CostOptions plane_only = options.costs;
    plane_only.use_edge = plane_only.use_nid = false;
    const CostFunction plane_cost(plane_only, road.voxels_world);
    CostLevelOptions level_options;
    level_options.scale = options.schedule.front().scale;
    std::vector<CostLevelImage> levels;
    for (const CostImage& image : images) {
      levels.push_back(PrepareCostLevel(image, drive.stereo.camera, level_options));
    }
    const std::vector<RenderedView> no_views(levels.size());
    MinimizerOptions minimizer = options.minimizer;
    minimizer.max_evaluations = options.plane_first_evaluations;
    for (int axis : {0, 1, 5}) minimizer.lower[axis] = minimizer.upper[axis] = 0.0;
    const MinimizerResult plane = Minimize(
        [&](const Vector6d& x) {
          const CostBreakdown costs =
              plane_cost.Evaluate(levels, no_views, PerturbExtrinsic(initial_T_cam_vehicle, x));
          const TraceEntry entry{-1, ++evaluations, x, costs.total};
          result.trace.push_back(entry);
          if (callbacks.evaluation) callbacks.evaluation(entry, costs);
          return costs.total;
        },
        delta, minimizer);
    delta = plane.x;
  }
  if (options.lateral_grid) {
    // At the finest level: the blurred coarse renders shift the lateral optimum.
    LevelObjective objective(images, drive.stereo.camera, road_map, raycaster, cost,
                             options.schedule.back(), options);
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
    LevelObjective objective(images, drive.stereo.camera, road_map, raycaster, cost, level, options);
    MinimizerOptions minimizer = options.minimizer;
    minimizer.max_evaluations = level.max_evaluations;
    // Finer levels start near the coarse optimum: a smaller first simplex.
    if (level_index > 0) minimizer.initial_step *= 0.5;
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
      if (!improved) break;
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
    LevelObjective objective(images, drive.stereo.camera, road_map, raycaster, cost,
                             options.schedule.back(), options);
    const int n = options.sweep.steps_per_side;
    const double f_best = result.final_costs.total;
    for (int axis = 0; axis < 6; ++axis) {
      CostSweep sweep;
      sweep.axis = axis;
      const double range = axis < 3 ? options.sweep.range_m : options.sweep.range_rad;
      double width_sum = 0.0;
      for (int side : {-1, 1}) {
        double width = range;
        for (int k = 1; k <= n && width == range; ++k) {
          Vector6d x = delta;
          x[axis] += side * range * k / n;
          if (objective.Evaluate(PerturbExtrinsic(initial_T_cam_vehicle, x)).total >
              f_best + options.sweep.rise * std::abs(f_best)) {
            width = range * k / n;
          }
        }
        width_sum += width;
      }
      result.uncertainty[axis] = width_sum / 2.0;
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
