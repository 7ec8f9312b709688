// The image side of the costs built from the simulator's truth (road mask, road plane), and the
// road map of the straight test drive, for cost and calibration tests.
#pragma once

#include <memory>
#include <vector>

#include "calib/cost/cost_image.h"
#include "calib/io/drive.h"
#include "calib/map/local_map.h"
#include "calib/map/road_points.h"
#include "render/disc_raycaster.h"

namespace roadcalib::test {

// The true road plane in the camera: the vehicle frame's z = 0 plane moved by T_cam_vehicle.
RoadPlaneModel TruePlane(const Eigen::Isometry3d& T_cam_vehicle);

// Grey image, the simulator's road mask and the true plane of a frame.
CostImage TruthCostImage(const Drive& drive, std::size_t frame);

struct SimRoadScene {
  const Drive* drive = nullptr;
  std::vector<std::size_t> frames;
  std::vector<CostImage> images;
  LocalMap map;
  RoadPoints road;
  PointMap road_map;
  std::unique_ptr<EmbreeDevice> device;
  std::unique_ptr<DiscRaycaster> raycaster;  // over road_map
};

// The straight test drive's frames 4 and 9 with the road of their map (built once).
const SimRoadScene& StraightRoadScene();

}  // namespace roadcalib::test
