// The calibration problem apart from its search: the chosen images, the road of the local map,
// and f_sum at any candidate extrinsic. The Calibrator (calibrator.h) prepares it once and
// minimises over it; experiments evaluate it anywhere (cost curves, subsets of the images,
// other cost options) without preparing it again.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calib/calibration_options.h"
#include "calib/cost/cost_function.h"
#include "calib/io/drive.h"
#include "calib/map/road_levelling.h"
#include "calib/map/scan_registration.h"
#include "render/disc_raycaster.h"
#include "render/embree/embree_device.h"
#include "render/splat_renderer.h"

namespace roadcalib {

// Steps 1 and 2 of the Calibrator's recipe. Neither copyable nor movable: the ray caster holds
// the road map by address.
class CalibrationProblem {
 public:
  // Chooses the images (among those with enough road mapped ahead of them), prepares them,
  // builds the local map and keeps its road. A drive where that cannot work gives a problem
  // whose failure() says why; bad input throws as the loaders do.
  CalibrationProblem(const Drive& drive, const CalibrationOptions& options,
                     const ProgressCallback& progress = {});
  // The same problem over some of `whole`'s images (indices into its images(), in that order):
  // the same map, road and odometry, without preparing them again (the split check).
  CalibrationProblem(const CalibrationProblem& whole, const std::vector<std::size_t>& images);
  CalibrationProblem(const CalibrationProblem&) = delete;
  CalibrationProblem& operator=(const CalibrationProblem&) = delete;

  const std::string& failure() const { return failure_; }
  bool usable() const { return failure_.empty(); }

  const PinholeCamera& camera() const { return camera_; }
  const ImageSelection& selection() const { return selection_; }
  const std::vector<CostImage>& images() const { return images_; }  // selection order
  const std::vector<int>& frames() const { return frames_; }
  std::size_t map_points() const { return map_points_; }
  double marking_relief_m_per_intensity() const { return marking_relief_m_per_intensity_; }
  const PointMap& road_map() const { return road_map_; }
  const std::vector<Eigen::Vector3f>& road_voxels_world() const { return road_voxels_world_; }
  const DiscRaycaster& raycaster() const { return *raycaster_; }
  // The whole map's surface for the geometry cost; null unless the options use it.
  const DiscIndex* disc_index() const { return disc_index_.get(); }
  // The camera's direction of travel against the odometry's over the whole drive, for the
  // travel cost; empty unless the options use it.
  const std::vector<TravelPair>& travel_pairs() const { return travel_pairs_; }
  const std::vector<StageTiming>& timings() const { return timings_; }
  // The registration of the scans, when the options ask for it (map.registration): the images'
  // poses and the map then come from the trajectory it corrected.
  const std::optional<ScanRegistrationReport>& scan_registration() const {
    return scan_registration_;
  }
  // The levelling of the odometry on the road, when the options ask for it (map.levelling).
  const std::optional<RoadLevellingReport>& road_levelling() const { return road_levelling_; }

 private:
  void Prepare(const Drive& drive, const CalibrationOptions& options,
               const ProgressCallback& progress);

  std::string failure_;
  PinholeCamera camera_;
  ImageSelection selection_;
  std::vector<CostImage> images_;
  std::vector<int> frames_;
  std::size_t map_points_ = 0;
  double marking_relief_m_per_intensity_ = 0.0;
  PointMap road_map_;
  std::vector<Eigen::Vector3f> road_voxels_world_;
  std::unique_ptr<EmbreeDevice> device_;
  std::unique_ptr<DiscRaycaster> raycaster_;
  std::shared_ptr<const DiscIndex> disc_index_;  // shared with the subsets
  std::vector<TravelPair> travel_pairs_;  // the whole drive's, in a subset too
  std::vector<StageTiming> timings_;
  std::optional<ScanRegistrationReport> scan_registration_;
  std::optional<RoadLevellingReport> road_levelling_;
};

// f_sum (eq. 11) at one pyramid level over some of the problem's images: renders the road map
// into each by splat, over the road points visible near the estimate (found again by ray casting
// when the estimate has moved far), and sums the costs. A cost set that needs no render (the
// plane alone) renders nothing.
class CalibrationObjective {
 public:
  // image_indices: into problem.images(); empty means all of them.
  CalibrationObjective(const CalibrationProblem& problem, const CostOptions& costs,
                       const PyramidLevel& level, const CalibrationOptions& options,
                       std::vector<std::size_t> image_indices = {});
  CostBreakdown Evaluate(const Eigen::Isometry3d& T_cam_vehicle);
  // Finds the visible road points at anchor and keeps them for every later evaluation, instead
  // of finding them again whenever the pose has moved visibility_refresh_m or _rad since. For
  // evaluations that each move one parameter from anchor by at most visibility_hold_m or _rad
  // (the cost curves): the refresh thresholds allow for all six moving
  // at once, and a sweep along one axis would find the set again every few steps (0.6 s each
  // at full scale on the default drive, against 0.07 s for an evaluation).
  void HoldVisibilityAt(const Eigen::Isometry3d& anchor_T_cam_vehicle);
  // The renders of the last evaluation (empty when the costs need none).
  const std::vector<RenderedView>& views() const { return views_; }
  const std::vector<CostLevelImage>& levels() const { return levels_; }

 private:
  void RefreshVisibilityIfFar(const Eigen::Isometry3d& T_cam_vehicle);
  void FindVisibility(const Eigen::Isometry3d& T_cam_vehicle);

  const CalibrationProblem* problem_;
  const CalibrationOptions* options_;
  CostFunction cost_;
  bool renders_;
  std::vector<CostLevelImage> levels_;
  std::vector<std::unique_ptr<SplatRenderer>> splats_;
  std::vector<RenderedView> views_;
  std::optional<Eigen::Isometry3d> visibility_pose_;
  bool visibility_held_ = false;
};

}  // namespace roadcalib
