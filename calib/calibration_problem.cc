#include "calib/calibration_problem.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <utility>

#include "calib/map/local_map.h"
#include "calib/map/odometry_refinement.h"
#include "calib/map/road_points.h"
#include "calib/stereo/stereo_motion.h"
#include "calib/stereo/stereo_points.h"
#include "render/common/elapsed.h"
#include "render/visibility.h"

namespace roadcalib {

CalibrationProblem::CalibrationProblem(const Drive& drive, const CalibrationOptions& options,
                                       const ProgressCallback& progress)
    : camera_(drive.stereo.camera) {
  if (!options.Check()) throw std::invalid_argument("CalibrationProblem: invalid options");
  const OdometryRefinement refined = RefineOdometry(drive, options.map, progress);
  scan_registration_ = refined.registration;
  road_levelling_ = refined.levelling;
  if (refined.registration) timings_.push_back({"scan registration", refined.registration_s});
  if (refined.levelling) timings_.push_back({"levelling on the road", refined.levelling_s});
  Prepare(refined.drive, options, progress);
}

CalibrationProblem::CalibrationProblem(const CalibrationProblem& whole,
                                       const std::vector<std::size_t>& images)
    : failure_(whole.failure_),
      camera_(whole.camera_),
      selection_(whole.selection_),
      map_points_(whole.map_points_),
      marking_relief_m_per_intensity_(whole.marking_relief_m_per_intensity_),
      road_map_(whole.road_map_),
      road_voxels_world_(whole.road_voxels_world_),
      disc_index_(whole.disc_index_),
      travel_pairs_(whole.travel_pairs_),
      timings_(whole.timings_),
      scan_registration_(whole.scan_registration_),
      road_levelling_(whole.road_levelling_) {
  if (!whole.usable()) throw std::invalid_argument("CalibrationProblem: " + whole.failure());
  for (const std::size_t i : images) {
    if (i >= whole.images_.size()) {
      throw std::out_of_range("CalibrationProblem: no image " + std::to_string(i));
    }
    images_.push_back(whole.images_[i]);
    frames_.push_back(whole.frames_[i]);
  }
  if (images_.empty()) throw std::invalid_argument("CalibrationProblem: no image in the subset");
  device_ = std::make_unique<EmbreeDevice>();
  raycaster_ = std::make_unique<DiscRaycaster>(*device_, road_map_);
}

void CalibrationProblem::Prepare(const Drive& drive, const CalibrationOptions& options,
                                 const ProgressCallback& progress) {
  // 1. Informative images (paper IV-A), among those with road mapped ahead of them.
  auto start = SteadyClock::now();
  Drive candidates = drive;
  const double ahead = std::min(options.min_path_ahead_m, options.map.window_ahead_m);
  // The map ends with the last scan (KITTI's OXTS may run on well past it).
  double last_scan_s = drive.trajectory.StartTime();
  for (const ScanRecord& scan : drive.scans) last_scan_s = std::max(last_scan_s, scan.timestamp_s);
  const double end_m =
      drive.trajectory.DistanceAtM(std::min(last_scan_s, drive.trajectory.EndTime()));
  candidates.frames.clear();
  for (const StereoFrame& frame : drive.frames) {
    if (end_m - drive.trajectory.DistanceAtM(frame.timestamp_s) >= ahead) {
      candidates.frames.push_back(frame);
    }
  }
  if (candidates.frames.empty()) {
    failure_ = "the drive is too short: no image has " + std::to_string(static_cast<int>(ahead)) +
               " m of road scanned after it, which the map needs";
    return;
  }
  selection_ = SelectImages(candidates, options.selection, progress);
  timings_.push_back({"image selection", SecondsSince(start)});
  if (!selection_.IsUsable()) {
    failure_ = "no usable image: " + (selection_.message.empty()
                                          ? std::string("no road or vanishing point found")
                                          : selection_.message);
    return;
  }
  start = SteadyClock::now();
  std::vector<double> times;
  for (std::size_t k : selection_.selected) {
    const ImageAnalysis& chosen = selection_.images[k];
    const auto frame = std::find_if(drive.frames.begin(), drive.frames.end(),
                                    [&](const StereoFrame& f) {
                                      return f.frame_index == chosen.frame_index;
                                    });
    StereoImages stereo;
    const ImageAnalysis analysis = AnalyseImage(drive, *frame, options.selection.analysis, &stereo);
    CostImage image;
    image.frame_index = frame->frame_index;
    image.T_vehicle_world = drive.trajectory.T_world_vehicle(frame->timestamp_s).inverse();
    image.grey = stereo.image;
    image.road_mask = stereo.road_mask;
    if (analysis.plane.found) {
      image.plane = RoadPlaneModel{analysis.plane.normal, analysis.plane.distance_m};
    }
    if (options.costs.use_geometry) {
      image.stereo_points_cam = TriangulateStereoPoints(stereo.disparity, drive.stereo,
                                                        analysis.plane, options.costs.geometry.points);
    }
    images_.push_back(std::move(image));
    times.push_back(frame->timestamp_s);
    frames_.push_back(frame->frame_index);
    ReportProgress(progress, "preparing images", images_.size(), selection_.selected.size());
  }
  timings_.push_back({"image preparation", SecondsSince(start)});
  if (options.costs.use_travel) {
    start = SteadyClock::now();
    travel_pairs_ = MakeTravelPairs(EstimateDriveMotions(drive, options.costs.travel.motion, progress),
                                    drive.trajectory, options.costs.travel);
    timings_.push_back({"the camera's motion", SecondsSince(start)});
    if (travel_pairs_.empty()) {
      failure_ = "the camera's motion could not be followed between any two images";
      return;
    }
  }

  // 2. The local map and its road (paper III-B, IV-B).
  start = SteadyClock::now();
  const LocalMap map = BuildLocalMap(drive, times, options.map, progress);
  map_points_ = map.points.size();
  if (options.costs.use_geometry) {
    ReportProgress(progress, "indexing the map's surface", 0, 1);
    disc_index_ = std::make_shared<const DiscIndex>(map.points, options.costs.geometry.map);
    ReportProgress(progress, "indexing the map's surface", 1, 1);
  }
  marking_relief_m_per_intensity_ = map.surface.relief_m_per_intensity;
  timings_.push_back({"local map", SecondsSince(start)});
  start = SteadyClock::now();
  ReportProgress(progress, "finding road points", 0, 1);
  RoadPoints road = ExtractRoadPoints(map.points, drive.trajectory, drive.trajectory.StartTime(),
                                      drive.trajectory.EndTime(), options.road);
  ReportProgress(progress, "finding road points", 1, 1);
  timings_.push_back({"road points", SecondsSince(start)});
  if (road.empty()) {
    failure_ = "no road in the local map: " + road.message;
    return;
  }
  road_map_ = SubsetOf(map.points, road.map_indices);
  if (options.stretch_road_intensity) {
    StretchIntensities(options.road_intensity_low, options.road_intensity_high, &road_map_);
  }
  road_voxels_world_ = std::move(road.voxels_world);
  device_ = std::make_unique<EmbreeDevice>();
  raycaster_ = std::make_unique<DiscRaycaster>(*device_, road_map_);
}

CalibrationObjective::CalibrationObjective(const CalibrationProblem& problem,
                                           const CostOptions& costs, const PyramidLevel& level,
                                           const CalibrationOptions& options,
                                           std::vector<std::size_t> image_indices)
    : problem_(&problem),
      options_(&options),
      cost_(costs, problem.road_voxels_world(), problem.disc_index(), &problem.travel_pairs()),
      renders_(costs.use_edge || costs.use_nid) {
  if (!problem.usable()) throw std::invalid_argument("CalibrationObjective: " + problem.failure());
  if (image_indices.empty()) {
    for (std::size_t i = 0; i < problem.images().size(); ++i) image_indices.push_back(i);
  }
  CostLevelOptions level_options;
  level_options.scale = level.scale;
  level_options.blur_sigma_px = level.blur_sigma_px;
  level_options.marking_edges = costs.edge.camera_marking_edges;
  level_options.marking_regions = costs.edge.edges == EdgeAlignmentOptions::Edges::kPaint;
  for (std::size_t i : image_indices) {
    if (i >= problem.images().size()) {
      throw std::out_of_range("CalibrationObjective: no image " + std::to_string(i));
    }
    levels_.push_back(PrepareCostLevel(problem.images()[i], problem.camera(), level_options));
  }
  // The splats are made when their first visible set is found (FindVisibility), before any
  // render: made here they would draw, and prepare, the whole road map first.
  if (renders_ && !options.ray_cast) splats_.resize(levels_.size());
}

CostBreakdown CalibrationObjective::Evaluate(const Eigen::Isometry3d& T_cam_vehicle) {
  views_.assign(levels_.size(), RenderedView{});
  if (renders_) {
    if (!options_->ray_cast) RefreshVisibilityIfFar(T_cam_vehicle);
    tbb::parallel_for(std::size_t{0}, levels_.size(), [&](std::size_t i) {
      RenderOptions render;
      render.scale = levels_[i].options.scale;
      render.region = levels_[i].render_region;
      const Eigen::Isometry3d T_cam_world = T_cam_vehicle * levels_[i].source->T_vehicle_world;
      views_[i] = options_->ray_cast
                      ? problem_->raycaster().Render(problem_->camera(), T_cam_world, render)
                      : splats_[i]->Render(problem_->camera(), T_cam_world, render);
    });
  }
  return cost_.Evaluate(levels_, views_, T_cam_vehicle);
}

void CalibrationObjective::HoldVisibilityAt(const Eigen::Isometry3d& anchor_T_cam_vehicle) {
  if (!renders_ || options_->ray_cast) return;
  FindVisibility(anchor_T_cam_vehicle);
  visibility_held_ = true;
}

void CalibrationObjective::RefreshVisibilityIfFar(const Eigen::Isometry3d& T_cam_vehicle) {
  if (visibility_pose_) {
    if (visibility_held_) return;
    const Eigen::Isometry3d moved = visibility_pose_->inverse() * T_cam_vehicle;
    if (moved.translation().norm() < options_->visibility_refresh_m &&
        RotationAngle(moved) < options_->visibility_refresh_rad) {
      return;
    }
  }
  FindVisibility(T_cam_vehicle);
}

void CalibrationObjective::FindVisibility(const Eigen::Isometry3d& T_cam_vehicle) {
  VisibilityOptions visibility;
  visibility.scale = levels_.front().options.scale * options_->visibility_oversampling;
  visibility.margin_px = options_->visibility_margin_px;
  for (std::size_t i = 0; i < levels_.size(); ++i) {
    VisibleSet visible = FindVisiblePoints(problem_->raycaster(), problem_->camera(),
                                           T_cam_vehicle * levels_[i].source->T_vehicle_world,
                                           visibility);
    if (splats_[i]) {
      splats_[i]->SetVisiblePoints(std::move(visible));
    } else {
      splats_[i] = std::make_unique<SplatRenderer>(problem_->road_map(), options_->splat,
                                                   std::move(visible));
    }
  }
  visibility_pose_ = T_cam_vehicle;
}

}  // namespace roadcalib
