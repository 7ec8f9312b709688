// Each cost on a synthetic view with a known answer: the striped road and wall of the renderer
// tests, whose "camera image" is the map's own render at the true pose with the contrast
// inverted (camera and LiDAR disagree on brightness, as they do on real paint), and whose road
// plane is z = 0. Every cost is lowest at the truth and rises away from it.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "calib/cost/cost_function.h"
#include "render/disc_raycaster.h"
#include "render/geometry/rigid_transform.h"
#include "tests/render/synthetic_map.h"

namespace roadcalib {
namespace {

const char* kAxes[] = {"x", "y", "z", "roll", "pitch", "yaw"};

class SyntheticViewCosts : public testing::Test {
 protected:
  void SetUp() override {
    scene_.wall = true;
    scene_.wall_x_m = 12.0;
    scene_.stripe_period_m = 1.4;
    map_ = scene_.Build();
    raycaster_ = std::make_unique<DiscRaycaster>(device_, map_);
    camera_ = PinholeCamera{640, 280, 400.0, 400.0, 319.5, 139.5};
    // The camera's pose as a T_cam_vehicle with the vehicle frame equal to the world at t = 0.
    T_cam_vehicle_ = test::RoadCameraPose_T_cam_world(8.0);
    const RenderedView truth = raycaster_->Render(camera_, T_cam_vehicle_, RenderOptions{});
    image_.T_vehicle_world = Eigen::Isometry3d::Identity();
    truth.intensity.convertTo(image_.grey, CV_8U, -200.0, 230.0);  // inverted contrast
    image_.road_mask = cv::Mat(camera_.height, camera_.width, CV_8U, cv::Scalar(255));
    RoadPlaneModel plane;
    plane.normal = T_cam_vehicle_.rotation() * Eigen::Vector3d::UnitZ();
    plane.distance_m = -plane.normal.dot(T_cam_vehicle_.translation());
    image_.plane = plane;
    for (const Eigen::Vector3f& p : map_.points_world) {
      if (p.z() == 0.0F) road_points_.push_back(p);
    }
    CostLevelOptions level;
    level.scale = 1.0;
    levels_.push_back(PrepareCostLevel(image_, camera_, level));
  }

  double TermAt(const CostFunction& f, const std::string& term, const Vector6d& delta) const {
    Eigen::Isometry3d T_vehicle_cam = T_cam_vehicle_.inverse();
    T_vehicle_cam.linear() = RotationFromRpy(delta[3], delta[4], delta[5]) * T_vehicle_cam.linear();
    T_vehicle_cam.translation() += delta.head<3>();
    const Eigen::Isometry3d T = T_vehicle_cam.inverse();
    std::vector<RenderedView> views{raycaster_->Render(camera_, T, RenderOptions{})};
    return f.Evaluate(levels_, views, T).Find(term)->value;
  }

  void ExpectMinimumAtTruth(CostOptions options, const std::string& term,
                            const std::vector<int>& axes) {
    options.use_edge = term == "edge";
    options.use_nid = term == "nid";
    options.use_plane = term == "plane";
    options.use_geometry = false;  // the synthetic views have no stereo points
    const CostFunction f(options, road_points_);
    const double truth = TermAt(f, term, Vector6d::Zero());
    for (int axis : axes) {
      for (double step : {0.5, 1.0, 2.0}) {  // higher at every distance from the truth
        Vector6d delta = Vector6d::Zero();
        delta[axis] = step * (axis < 3 ? 0.05 : 0.5 * M_PI / 180.0);
        const double plus = TermAt(f, term, delta);
        const double minus = TermAt(f, term, -delta);
        EXPECT_GT(plus, truth) << term << " " << kAxes[axis] << " +" << step;
        EXPECT_GT(minus, truth) << term << " " << kAxes[axis] << " -" << step;
      }
    }
  }

  test::StripedRoad scene_;
  PointMap map_;
  EmbreeDevice device_;
  std::unique_ptr<DiscRaycaster> raycaster_;
  PinholeCamera camera_;
  Eigen::Isometry3d T_cam_vehicle_;
  CostImage image_;
  std::vector<Eigen::Vector3f> road_points_;
  std::vector<CostLevelImage> levels_;
};

TEST_F(SyntheticViewCosts, EdgeAlignment) {
  // x is seen through the wall's foot only, which the road mask's edges do not include.
  ExpectMinimumAtTruth(CostOptions::Default(), "edge", {1, 2, 3, 4, 5});
}

TEST_F(SyntheticViewCosts, Nid) {
  ExpectMinimumAtTruth(CostOptions::Default(), "nid", {0, 1, 2, 3, 4, 5});
}

TEST_F(SyntheticViewCosts, PlaneFitting) {
  ExpectMinimumAtTruth(CostOptions::Default(), "plane", {2, 3, 4});
}

}  // namespace
}  // namespace roadcalib
