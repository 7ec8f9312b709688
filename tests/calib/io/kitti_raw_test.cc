#include "calib/io/kitti_raw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "calib/io/key_value_file.h"
#include "render/common/angles.h"
#include "render/geometry/rigid_transform.h"
#include "report/overlay.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

// T_cam0rect_velo as the KITTI devkit composes it: R_rect_00 * [R|T]_velo_to_cam.
Eigen::Isometry3d DevkitRectifiedCam0FromVelo() {
  const auto date = test::KittiRawDrive("0002").parent_path();
  const KeyValueFile cam = KeyValueFile::Read(date / "calib_cam_to_cam.txt");
  const KeyValueFile velo = KeyValueFile::Read(date / "calib_velo_to_cam.txt");
  Eigen::Matrix4d R_rect = Eigen::Matrix4d::Identity();
  R_rect.topLeftCorner<3, 3>() = cam.Matrix("R_rect_00", 3, 3);
  Eigen::Matrix4d velo_to_cam = Eigen::Matrix4d::Identity();
  velo_to_cam.topLeftCorner<3, 3>() = velo.Matrix("R", 3, 3);
  velo_to_cam.topRightCorner<3, 1>() = velo.Matrix("T", 3, 1);
  Eigen::Isometry3d T;
  T.matrix() = R_rect * velo_to_cam;
  return T;
}

TEST(KittiRaw, Drive0002HasTenFramesOverAboutEightMetres) {
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0002"), DriveLoadOptions{});
  EXPECT_EQ(drive.format, DriveFormat::kKittiRaw);
  EXPECT_EQ(drive.frames.size(), 10u);
  EXPECT_EQ(drive.scans.size(), 10u);
  ASSERT_EQ(drive.lidars.size(), 1u);
  EXPECT_EQ(drive.stereo.camera.width, 1242);
  EXPECT_EQ(drive.stereo.camera.height, 375);
  EXPECT_NEAR(drive.stereo.camera.fx, 721.5377, 1e-4);
  EXPECT_TRUE(drive.stereo.PartnerIsRight());
  EXPECT_NEAR(drive.stereo.BaselineM(), 387.5744 / 721.5377, 1e-6);
  const double length =
      drive.trajectory.PathLengthM(drive.frames.front().timestamp_s, drive.frames.back().timestamp_s);
  EXPECT_NEAR(length, 8.0, 0.5);
  EXPECT_NEAR(drive.frames.back().timestamp_s - drive.frames.front().timestamp_s, 0.93, 0.01);
}

TEST(KittiRaw, Drive0009HasFiftyOneFramesAndTheWholeOxtsTrajectory) {
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0009"), DriveLoadOptions{});
  EXPECT_EQ(drive.frames.size(), 51u);
  EXPECT_EQ(drive.scans.size(), 51u);
  EXPECT_EQ(drive.trajectory.size(), 447u);
  EXPECT_EQ(drive.frames.back().frame_index, 50);
}

TEST(KittiRaw, GroundTruthIsVeloToCamComposedWithRectRotation) {
  for (const char* number : {"0002", "0009"}) {
    const Drive drive = LoadKittiRawDrive(test::KittiRawDrive(number), DriveLoadOptions{});
    ASSERT_TRUE(drive.ground_truth_T_cam_vehicle);
    const Eigen::Isometry3d T_cam_lidar = drive.T_cam_lidar(0, *drive.ground_truth_T_cam_vehicle);
    // The loader orthonormalises rotations; the devkit's product is orthonormal to ~1e-6.
    EXPECT_LT((T_cam_lidar.matrix() - DevkitRectifiedCam0FromVelo().matrix()).cwiseAbs().maxCoeff(),
              1e-5)
        << number;
  }
}

TEST(KittiRaw, RightCameraIsACameraOfItsOwn) {
  DriveLoadOptions options;
  options.camera = 1;
  const Drive right = LoadKittiRawDrive(test::KittiRawDrive("0002"), options);
  const Drive left = LoadKittiRawDrive(test::KittiRawDrive("0002"), DriveLoadOptions{});
  EXPECT_EQ(right.camera_name, "cam1");
  EXPECT_EQ(right.partner_name, "cam0");
  EXPECT_FALSE(right.stereo.PartnerIsRight());
  EXPECT_NEAR(right.stereo.BaselineM(), left.stereo.BaselineM(), 1e-12);
  EXPECT_NE(right.frames[0].image.string().find("image_01"), std::string::npos);
  // The right camera sits one baseline along the left camera's +x: p_right = p_left - (b, 0, 0).
  const Eigen::Isometry3d T_right_left =
      *right.ground_truth_T_cam_vehicle * left.ground_truth_T_cam_vehicle->inverse();
  EXPECT_TRUE(T_right_left.translation().isApprox(Eigen::Vector3d(-left.stereo.BaselineM(), 0, 0),
                                                  1e-9));
  EXPECT_LT(RotationAngle(T_right_left), 1e-12);
}

TEST(KittiRaw, FrameRangeKeepsFramesButEveryScan) {
  DriveLoadOptions options;
  options.frames = FrameRange::Parse("2:5");
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0002"), options);
  ASSERT_EQ(drive.frames.size(), 3u);
  EXPECT_EQ(drive.frames.front().frame_index, 2);
  EXPECT_EQ(drive.frames.back().frame_index, 4);
  // The map of frame 2 needs the scans taken after frame 4 too.
  EXPECT_EQ(drive.scans.size(), 10u);
}

TEST(KittiRaw, AzimuthCropKeepsOnlyTheRearHalf) {
  DriveLoadOptions options;
  options.lidar_azimuth_deg = AzimuthRange{90.0, 270.0};
  const Drive cropped = LoadKittiRawDrive(test::KittiRawDrive("0002"), options);
  const Drive full = LoadKittiRawDrive(test::KittiRawDrive("0002"), DriveLoadOptions{});
  const LidarScan rear = cropped.LoadScan(cropped.scans[0]);
  const LidarScan all = full.LoadScan(full.scans[0]);
  EXPECT_GT(rear.size(), all.size() / 4);
  EXPECT_LT(rear.size(), all.size() * 3 / 4);
  for (const Eigen::Vector3f& p : rear.points_lidar) ASSERT_LE(p.x(), 1e-4F);
  // Cropped to the rear, the scan of the same instant puts no point into the forward camera.
  const Eigen::Isometry3d T_cam_lidar = cropped.T_cam_lidar(0, *cropped.ground_truth_T_cam_vehicle);
  int in_image = 0;
  for (const Eigen::Vector3f& p : rear.points_lidar) {
    const auto uv = cropped.stereo.camera.Project(T_cam_lidar * p.cast<double>(), 0.5);
    if (uv && cropped.stereo.camera.Contains(*uv)) ++in_image;
  }
  EXPECT_EQ(in_image, 0);
}

TEST(KittiRaw, ParsesTimestampsAsUtcSeconds) {
  double t = 0.0;
  ASSERT_TRUE(ParseKittiTimestamp("2011-09-26 13:02:44.335092332", &t));
  EXPECT_NEAR(t, 1317042164.335092332, 1e-6);  // date -u -d '2011-09-26 13:02:44' +%s
  EXPECT_FALSE(ParseKittiTimestamp("2011-09-26", &t));
  EXPECT_FALSE(ParseKittiTimestamp("2011-13-26 13:02:44.3", &t));
  EXPECT_FALSE(ParseKittiTimestamp("2011-09-26 13:02:44.3 extra", &t));
}

// The scanner triggers the cameras as it faces forward: an image was taken at its scan's stamp,
// not at image_00's, which comes about 17 ms later (docs/frames.md).
// The direction of travel between two poses, in the first one's frame: (heading, pitch), degrees.
std::pair<double, double> TravelDirectionDeg(const Trajectory& trajectory, std::size_t from,
                                             std::size_t to) {
  const Eigen::Vector3d step =
      (trajectory.poses()[from].inverse() * trajectory.poses()[to]).translation();
  return {kRadToDeg * std::atan2(step.y(), step.x()),
          kRadToDeg * std::atan2(step.z(), std::hypot(step.x(), step.y()))};
}

Drive Drive0013WithPositions(OxtsPositions positions) {
  DriveLoadOptions options;
  options.oxts_positions = positions;
  return LoadKittiRawDrive(test::KittiRawDrive("0013"), options);
}

TEST(KittiRaw, PositionsFromTheOxtsVelocityKeepToItsAttitudeOverSeconds) {
  // Drive 0013's OXTS has no RTK fix: its GPS-blended positions run up to about 2 degrees
  // across its own heading over 0.4 s; the body velocity integrated with the attitude runs
  // as its own vl / vf say, within about 1.3 degrees.
  const Drive gps = Drive0013WithPositions(OxtsPositions::kGps);
  const Drive velocity = Drive0013WithPositions(OxtsPositions::kVelocity);
  ASSERT_EQ(gps.trajectory.size(), velocity.trajectory.size());
  const std::size_t last = gps.trajectory.size() - 1;
  const double gps_length = gps.trajectory.PathLengthM(gps.trajectory.StartTime(), gps.trajectory.EndTime());
  const double velocity_length =
      velocity.trajectory.PathLengthM(velocity.trajectory.StartTime(), velocity.trajectory.EndTime());
  EXPECT_NEAR(velocity_length / gps_length, 1.0, 0.01);
  double gps_worst_heading = 0.0, velocity_worst_heading = 0.0;
  for (std::size_t i = 0; i + 4 <= last; i += 4) {
    EXPECT_TRUE(gps.trajectory.poses()[i].linear().isApprox(velocity.trajectory.poses()[i].linear()));
    gps_worst_heading = std::max(gps_worst_heading, std::abs(TravelDirectionDeg(gps.trajectory, i, i + 4).first));
    const auto [heading, pitch] = TravelDirectionDeg(velocity.trajectory, i, i + 4);
    velocity_worst_heading = std::max(velocity_worst_heading, std::abs(heading));
    EXPECT_LT(std::abs(pitch), 1.0) << "from pose " << i;
  }
  EXPECT_GT(gps_worst_heading, 2.0);
  EXPECT_LT(velocity_worst_heading, 1.5);  // the OXTS's own vl / vf
}

// The numbers of one OXTS sample of drive 0013 (oxts/data/NNNNNNNNNN.txt).
std::vector<double> OxtsNumbers0013(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%010zu.txt", index);
  std::ifstream in(test::KittiRawDrive("0013") / "oxts" / "data" / name);
  std::vector<double> numbers;
  for (double x = 0; in >> x;) numbers.push_back(x);
  return numbers;
}

TEST(KittiRaw, TheVelocitysPathClimbsAsTheOxtsSaysAgainstItsOwnPitch) {
  // vf and vl lie along the earth's surface and vu is perpendicular to it (dataformat.txt): the
  // direction of travel, seen from the car, rises by the path's climb atan(vu / |vf, vl|) plus
  // the car's own nose-down pitch. Turned by the whole attitude as if they were the body's, the
  // path would rise by the climb alone, 0.26 degree less on drive 0013.
  const Drive velocity = Drive0013WithPositions(OxtsPositions::kVelocity);
  std::vector<double> misfits;
  for (std::size_t i = 0; i + 1 < velocity.trajectory.size(); i += 4) {
    const std::vector<double> sample = OxtsNumbers0013(i);
    ASSERT_GE(sample.size(), 11u);
    const double climb_deg = kRadToDeg * std::atan2(sample[10], std::hypot(sample[8], sample[9]));
    const double pitch_deg = kRadToDeg * sample[4];  // positive: nose down
    misfits.push_back(TravelDirectionDeg(velocity.trajectory, i, i + 1).second -
                      (climb_deg + pitch_deg));
  }
  std::sort(misfits.begin(), misfits.end());
  EXPECT_NEAR(misfits[misfits.size() / 2], 0.0, 0.03);
}

TEST(KittiRaw, HorizontalPositionsFromTheVelocityKeepTheAltitude) {
  const Drive gps = Drive0013WithPositions(OxtsPositions::kGps);
  const Drive horizontal = Drive0013WithPositions(OxtsPositions::kVelocityHorizontal);
  const Drive velocity = Drive0013WithPositions(OxtsPositions::kVelocity);
  double height_gap = 0.0;
  for (std::size_t i = 0; i < gps.trajectory.size(); ++i) {
    const Eigen::Vector3d gps_position = gps.trajectory.poses()[i].translation();
    const Eigen::Vector3d horizontal_position = horizontal.trajectory.poses()[i].translation();
    const Eigen::Vector3d velocity_position = velocity.trajectory.poses()[i].translation();
    EXPECT_DOUBLE_EQ(horizontal_position.z(), gps_position.z());
    EXPECT_NEAR((horizontal_position - velocity_position).head<2>().norm(), 0.0, 1e-9);
    height_gap = std::max(height_gap, std::abs(velocity_position.z() - gps_position.z()));
  }
  EXPECT_GT(height_gap, 0.1);  // the velocity's height has drifted from the altitude
}

TEST(KittiRaw, OxtsPositionsAreNamedAsTheCommandLineNamesThem) {
  for (OxtsPositions positions :
       {OxtsPositions::kGps, OxtsPositions::kVelocity, OxtsPositions::kVelocityHorizontal}) {
    EXPECT_EQ(ParseOxtsPositions(OxtsPositionsName(positions)), positions);
  }
  EXPECT_THROW(ParseOxtsPositions("lidar"), std::invalid_argument);
}

TEST(KittiRaw, ImagesTakeTheStampOfTheScanThatTriggeredThem) {
  for (const char* number : {"0002", "0009", "0013"}) {
    const auto folder = test::KittiRawDrive(number);
    const Drive drive = LoadKittiRawDrive(folder, DriveLoadOptions{});
    std::ifstream camera_file(folder / "image_00" / "timestamps.txt");
    std::vector<double> camera_times;
    for (std::string line; std::getline(camera_file, line);) {
      double t = std::nan("");
      ParseKittiTimestamp(line, &t);
      camera_times.push_back(t);
    }
    std::size_t matched = 0;
    for (const StereoFrame& frame : drive.frames) {
      const auto scan = std::find_if(drive.scans.begin(), drive.scans.end(), [&](const ScanRecord& s) {
        return s.frame_index == frame.frame_index;
      });
      const double delay = camera_times.at(static_cast<std::size_t>(frame.frame_index)) -
                           frame.timestamp_s;
      // Where a scan lost its stamp (drive 0009 lost four) the image takes its own less the
      // drive's usual delay: the same 10-25 ms either way.
      EXPECT_GT(delay, 0.010) << number << " frame " << frame.frame_index;
      EXPECT_LT(delay, 0.025) << number << " frame " << frame.frame_index;
      if (scan != drive.scans.end()) {
        EXPECT_DOUBLE_EQ(frame.timestamp_s, scan->timestamp_s) << number << " frame " << frame.frame_index;
        ++matched;
      }
    }
    EXPECT_GT(matched, drive.frames.size() / 2) << number;
  }
}

// Mutual information (nats) between LiDAR reflectance and the grey level of the pixel each point
// projects to: Pandey et al.'s alignment measure, a check independent of roadcalib's costs.
double ReflectanceGreyMutualInformation(const Drive& drive, const LidarScan& scan,
                                        const cv::Mat& image, const Eigen::Isometry3d& T_cam_lidar) {
  constexpr int kBins = 32;
  Eigen::MatrixXd joint = Eigen::MatrixXd::Zero(kBins, kBins);
  double count = 0.0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const auto uv = drive.stereo.camera.Project(T_cam_lidar * scan.points_lidar[i].cast<double>(), 1.0);
    if (!uv || !drive.stereo.camera.Contains(*uv)) continue;
    const int grey = image.at<uchar>(static_cast<int>(std::lround(uv->y())),
                                     static_cast<int>(std::lround(uv->x())));
    const int a = std::min(kBins - 1, grey * kBins / 256);
    const int b = std::min(kBins - 1, static_cast<int>(scan.intensity[i] * kBins));
    joint(a, b) += 1.0;
    count += 1.0;
  }
  joint /= count;
  const Eigen::VectorXd pa = joint.rowwise().sum();
  const Eigen::RowVectorXd pb = joint.colwise().sum();
  double mi = 0.0;
  for (int a = 0; a < kBins; ++a) {
    for (int b = 0; b < kBins; ++b) {
      if (joint(a, b) > 0.0) mi += joint(a, b) * std::log(joint(a, b) / (pa(a) * pb(b)));
    }
  }
  return mi;
}

TEST(KittiRaw, GroundTruthProjectsScanOntoMatchingImageContent) {
  const Drive drive = LoadKittiRawDrive(test::KittiRawDrive("0002"), DriveLoadOptions{});
  const LidarScan scan = drive.LoadScan(drive.scans[0]);
  const cv::Mat image = drive.LoadImage(drive.frames[0]);
  const Eigen::Isometry3d T_cam_lidar = drive.T_cam_lidar(0, *drive.ground_truth_T_cam_vehicle);

  // Conventions: thousands of points land in the image, and the road (points about 1.7 m below
  // the LiDAR) lands in the image's lower part, below the principal point.
  std::vector<Eigen::Vector3f> points_cam;
  std::vector<float> depth;
  int road_in_image = 0;
  int road_below_centre = 0;
  for (const Eigen::Vector3f& p : scan.points_lidar) {
    const Eigen::Vector3d p_cam = T_cam_lidar * p.cast<double>();
    const auto uv = drive.stereo.camera.Project(p_cam, 1.0);
    if (!uv || !drive.stereo.camera.Contains(*uv)) continue;
    points_cam.push_back(p_cam.cast<float>());
    depth.push_back(static_cast<float>(p_cam.z()));
    if (p.z() < -1.5F) {
      ++road_in_image;
      if (uv->y() > drive.stereo.camera.cy) ++road_below_centre;
    }
  }
  EXPECT_GT(points_cam.size(), 15000u);
  ASSERT_GT(road_in_image, 1000);
  EXPECT_GT(road_below_centre, 0.99 * road_in_image);

  // Content: reflectance and grey level share most information at the true extrinsic; turning
  // the camera by 2 degrees or moving it by 0.3 m about any axis loses some of it.
  const double mi_truth = ReflectanceGreyMutualInformation(drive, scan, image, T_cam_lidar);
  for (int axis = 0; axis < 6; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      Vector6d delta = Vector6d::Zero();
      delta[axis] = sign * (axis < 3 ? 0.3 : 2.0 * kDegToRad);
      const double mi = ReflectanceGreyMutualInformation(drive, scan, image,
                                                         FromXyzRpy(delta) * T_cam_lidar);
      EXPECT_GT(mi_truth, mi) << "axis " << axis << " sign " << sign;
    }
  }

  // For people: the overlay, coloured by depth (look at it once).
  OverlayOptions overlay;
  overlay.value_min = 2.0;
  overlay.value_max = 40.0;
  const auto dir = test::ScratchDir("kitti_raw_projection");
  cv::imwrite((dir / "drive0002_frame0_depth.png").string(),
              DrawPointOverlay(image, drive.stereo.camera, points_cam, depth, overlay));
}

}  // namespace
}  // namespace roadcalib
