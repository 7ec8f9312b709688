// The ready-to-paste forms of the extrinsic read back to the transform they were written from.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "calib/io/extrinsic_formats.h"
#include "calib/io/key_value_file.h"
#include "render/geometry/rigid_transform.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

const ExtrinsicFormat& Find(const std::vector<ExtrinsicFormat>& formats, const std::string& file) {
  for (const ExtrinsicFormat& format : formats) {
    if (format.file == file) return format;
  }
  throw std::runtime_error("no " + file);
}

// The numbers that follow each "--NAME " of a command line.
std::map<std::string, double> Flags(const std::string& line) {
  std::map<std::string, double> values;
  const std::regex flag("--([a-z]+) ([-+0-9.e]+)");
  for (std::sregex_iterator it(line.begin(), line.end(), flag), end; it != end; ++it) {
    values[(*it)[1]] = std::stod((*it)[2]);
  }
  return values;
}

class ExtrinsicFormats : public testing::Test {
 protected:
  // A camera looking forward on the vehicle, pitched and turned a little, and a LiDAR on the roof.
  const Eigen::Isometry3d T_vehicle_cam =
      FromXyzRpy((Vector6d() << 1.2, -0.3, 1.6, -M_PI / 2 - 0.02, 0.03, -M_PI / 2 + 0.05).finished());
  const Eigen::Isometry3d T_vehicle_lidar =
      FromXyzRpy((Vector6d() << 0.5, 0.0, 1.9, 0.0, 0.01, 3.1).finished());
  const ExtrinsicFrames frames{"base_link", "cam_left_optical_frame"};
  const std::vector<ExtrinsicFormat> formats =
      roadcalib::ExtrinsicFormats(T_vehicle_cam, {{"roof", T_vehicle_lidar}}, frames);
};

TEST_F(ExtrinsicFormats, KittiTrIsTheLidarInTheCameraAsKittiReadsIt) {
  const auto dir = test::ScratchDir("extrinsic_formats_kitti");
  std::ofstream(dir / "calib.txt") << Find(formats, "extrinsic_kitti.txt").text;
  const KeyValueFile file = KeyValueFile::Read(dir / "calib.txt");
  Eigen::Isometry3d Tr = Eigen::Isometry3d::Identity();
  Tr.matrix().topRows<3>() = file.Matrix("Tr", 3, 4);
  EXPECT_TRUE(test::PosesNear(T_vehicle_cam.inverse() * T_vehicle_lidar, Tr, 1e-9, 1e-9));
  EXPECT_TRUE(file.Has("Tr_roof"));
}

TEST_F(ExtrinsicFormats, RosLinesPublishTheCamerasPoseOnTheVehicle) {
  const std::string text = Find(formats, "extrinsic_ros.txt").text;
  const std::string ros2 = text.substr(text.find("ros2 run"));
  const auto v = Flags(ros2);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << v.at("x"), v.at("y"), v.at("z");
  T.linear() = Eigen::Quaterniond(v.at("qw"), v.at("qx"), v.at("qy"), v.at("qz")).toRotationMatrix();
  EXPECT_TRUE(test::PosesNear(T_vehicle_cam, T, 1e-6, 1e-8));
  EXPECT_NE(ros2.find("--frame-id base_link --child-frame-id cam_left_optical_frame"), std::string::npos);
  // ROS 1: x y z qx qy qz qw parent child.
  std::istringstream ros1(text.substr(0, text.find('\n')));
  std::string rosrun, package, node, parent, child;
  double x, y, z, qx, qy, qz, qw;
  ASSERT_TRUE(ros1 >> rosrun >> package >> node >> x >> y >> z >> qx >> qy >> qz >> qw >> parent >> child);
  EXPECT_EQ(node, "static_transform_publisher");
  EXPECT_NEAR(qw, v.at("qw"), 1e-12);
  EXPECT_EQ(parent + " " + child, "base_link cam_left_optical_frame");
}

TEST_F(ExtrinsicFormats, UrdfAndAutowareGiveTheSamePose) {
  const std::string urdf = Find(formats, "extrinsic_urdf.xml").text;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(urdf, m, std::regex("xyz=\"([^\"]+)\" rpy=\"([^\"]+)\"")));
  Vector6d v;
  std::istringstream(m[1].str() + " " + m[2].str()) >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5];
  EXPECT_TRUE(test::PosesNear(T_vehicle_cam, FromXyzRpy(v), 1e-6, 1e-8));
  EXPECT_NE(urdf.find("<parent link=\"base_link\"/>"), std::string::npos);

  const YAML::Node yaml = YAML::Load(Find(formats, "extrinsic_autoware.yaml").text);
  const YAML::Node pose = yaml["base_link"]["cam_left_optical_frame"];
  Vector6d w;
  int k = 0;
  for (const char* key : {"x", "y", "z", "roll", "pitch", "yaw"}) w[k++] = pose[key].as<double>();
  EXPECT_TRUE(test::PosesNear(T_vehicle_cam, FromXyzRpy(w), 1e-6, 1e-8));
}

TEST_F(ExtrinsicFormats, TheMatricesSayTheConventionAndBothDirections) {
  const std::string text = Find(formats, "extrinsic.txt").text;
  EXPECT_NE(text.find("x forward, y left, z up"), std::string::npos);
  EXPECT_NE(text.find("x right, y down"), std::string::npos);
  EXPECT_NE(text.find("T_base_link_cam_left_optical_frame"), std::string::npos);
  EXPECT_NE(text.find("T_cam_left_optical_frame_base_link"), std::string::npos);
}

}  // namespace
}  // namespace roadcalib
