#include "tests/calib/cost/sim_cost_fixture.h"

#include <opencv2/imgcodecs.hpp>

#include "calib/io/native_drive.h"
#include "tests/render/sim/sim_test_drive.h"

namespace roadcalib::test {

RoadPlaneModel TruePlane(const Eigen::Isometry3d& T_cam_vehicle) {
  RoadPlaneModel plane;
  plane.normal = T_cam_vehicle.rotation() * Eigen::Vector3d::UnitZ();  // up, in the camera
  // n . p + d = 0 for p = T_cam_vehicle * (x, y, 0): d = -n . t.
  plane.distance_m = -plane.normal.dot(T_cam_vehicle.translation());
  return plane;
}

CostImage TruthCostImage(const Drive& drive, std::size_t frame_number) {
  const StereoFrame& frame = drive.frames.at(frame_number);
  CostImage image;
  image.frame_index = frame.frame_index;
  image.T_vehicle_world = drive.trajectory.T_world_vehicle(frame.timestamp_s).inverse();
  image.grey = drive.LoadImage(frame);
  image.road_mask = cv::imread(TruthImagePath(drive, "road_mask", frame.frame_index).string(),
                               cv::IMREAD_GRAYSCALE);
  image.plane = TruePlane(*drive.ground_truth_T_cam_vehicle);
  return image;
}

const SimRoadScene& StraightRoadScene() {
  static const SimRoadScene scene = [] {
    SimRoadScene s;
    s.drive = &sim::test::StraightTestDrive().drive;
    s.frames = {4, 9};
    std::vector<double> times;
    for (std::size_t f : s.frames) {
      s.images.push_back(TruthCostImage(*s.drive, f));
      times.push_back(s.drive->frames[f].timestamp_s);
    }
    s.map = BuildLocalMap(*s.drive, times, LocalMapOptions{});
    s.road = ExtractRoadPoints(s.map.points, s.drive->trajectory, s.drive->trajectory.StartTime(),
                               s.drive->trajectory.EndTime());
    s.road_map = SubsetOf(s.map.points, s.road.map_indices);
    s.device = std::make_unique<EmbreeDevice>();
    s.raycaster = std::make_unique<DiscRaycaster>(*s.device, s.road_map);
    return s;
  }();
  return scene;
}

}  // namespace roadcalib::test
