#include "tests/calib/io/drive_fixtures.h"

#include <fstream>
#include <iomanip>
#include <opencv2/core.hpp>
#include <random>

#include "calib/io/key_value_file.h"
#include "calib/io/kitti_common.h"
#include "calib/io/kitti_raw.h"
#include "calib/io/native_drive.h"
#include "render/geometry/rigid_transform.h"
#include "tests/test_support.h"

namespace roadcalib::test {
namespace fs = std::filesystem;

fs::path MakeKittiRawCopy(const std::string& name, const std::string& drive, int frames) {
  const fs::path source = KittiRawDrive(drive);
  const fs::path date = ScratchDir(name) / "2011_09_26";
  const fs::path target = date / source.filename();
  for (const char* calib : {"calib_cam_to_cam.txt", "calib_velo_to_cam.txt", "calib_imu_to_velo.txt"}) {
    fs::create_directories(date);
    fs::copy_file(source.parent_path() / calib, date / calib);
  }
  const struct {
    const char* folder;
    const char* extension;
  } streams[] = {{"image_00", ".png"}, {"image_01", ".png"}, {"oxts", ".txt"},
                 {"velodyne_points", ".bin"}};
  for (const auto& stream : streams) {
    fs::create_directories(target / stream.folder / "data");
    fs::copy_file(source / stream.folder / "timestamps.txt",
                  target / stream.folder / "timestamps.txt");
    for (int i = 0; i < frames; ++i) {
      const std::string file = KittiFrameName(i, 10) + stream.extension;
      fs::copy_file(source / stream.folder / "data" / file, target / stream.folder / "data" / file);
    }
  }
  return target;
}

namespace {

void WriteRow(std::ofstream& out, const Eigen::Matrix<double, 3, 4>& M) {
  for (int k = 0; k < 12; ++k) out << (k ? " " : "") << M(k / 4, k % 4);
  out << "\n";
}

}  // namespace

fs::path MakeKittiOdometryFixture(const std::string& name, const std::string& drive, int frames) {
  const fs::path raw = KittiRawDrive(drive);
  const fs::path root = ScratchDir(name);
  const fs::path sequence = root / "sequences" / "00";
  fs::create_directories(sequence / "image_0");
  fs::create_directories(sequence / "image_1");
  fs::create_directories(sequence / "velodyne");
  fs::create_directories(root / "poses");

  // Calibration straight from the raw text files.
  const KeyValueFile cam_to_cam = KeyValueFile::Read(raw.parent_path() / "calib_cam_to_cam.txt");
  const KeyValueFile velo_to_cam = KeyValueFile::Read(raw.parent_path() / "calib_velo_to_cam.txt");
  Eigen::Matrix4d R_rect = Eigen::Matrix4d::Identity();
  R_rect.topLeftCorner<3, 3>() = cam_to_cam.Matrix("R_rect_00", 3, 3);
  Eigen::Matrix4d T_cam0_velo = Eigen::Matrix4d::Identity();
  T_cam0_velo.topLeftCorner<3, 3>() = velo_to_cam.Matrix("R", 3, 3);
  T_cam0_velo.topRightCorner<3, 1>() = velo_to_cam.Matrix("T", 3, 1);
  const Eigen::Matrix4d Tr = R_rect * T_cam0_velo;
  {
    std::ofstream calib(sequence / "calib.txt");
    calib << std::setprecision(12);
    for (int i = 0; i < 4; ++i) {
      calib << "P" << i << ": ";
      WriteRow(calib, cam_to_cam.Matrix("P_rect_0" + std::to_string(i), 3, 4));
    }
    calib << "Tr: ";
    WriteRow(calib, Tr.topRows<3>());
  }

  // Poses of rectified cam0 from the raw drive's trajectory, world = cam0 at the first frame.
  const Drive raw_drive = LoadKittiRawDrive(raw, DriveLoadOptions{});
  const Eigen::Isometry3d T_vehicle_cam0 = raw_drive.ground_truth_T_cam_vehicle->inverse();
  const Eigen::Isometry3d T_world_cam0_first =
      raw_drive.trajectory.T_world_vehicle(raw_drive.frames[0].timestamp_s) * T_vehicle_cam0;
  std::ofstream times(sequence / "times.txt");
  std::ofstream poses(root / "poses" / "00.txt");
  times << std::setprecision(12);
  poses << std::setprecision(12);
  for (int i = 0; i < frames; ++i) {
    const StereoFrame& frame = raw_drive.frames[static_cast<std::size_t>(i)];
    times << frame.timestamp_s - raw_drive.frames[0].timestamp_s << "\n";
    const Eigen::Isometry3d T_world_cam0 =
        T_world_cam0_first.inverse() * raw_drive.trajectory.T_world_vehicle(frame.timestamp_s) *
        T_vehicle_cam0;
    WriteRow(poses, T_world_cam0.matrix().topRows<3>());
    const std::string raw_name = KittiFrameName(i, 10);
    const std::string odometry_name = KittiFrameName(i, 6);
    fs::copy_file(raw / "image_00/data" / (raw_name + ".png"), sequence / "image_0" / (odometry_name + ".png"));
    fs::copy_file(raw / "image_01/data" / (raw_name + ".png"), sequence / "image_1" / (odometry_name + ".png"));
    fs::copy_file(raw / "velodyne_points/data" / (raw_name + ".bin"),
                  sequence / "velodyne" / (odometry_name + ".bin"));
  }
  return sequence;
}

fs::path MakeSyntheticNativeDrive(const std::string& name, int frames) {
  Drive description;
  description.name = "synthetic " + name;
  description.camera_name = "cam_left";
  description.partner_name = "cam_right";
  description.stereo.camera.width = 64;
  description.stereo.camera.height = 48;
  description.stereo.camera.fx = description.stereo.camera.fy = 50.0;
  description.stereo.camera.cx = 31.5;
  description.stereo.camera.cy = 23.5;
  description.stereo.partner_x_m = 0.5;
  Vector6d left_pose, right_pose, truth, guess;
  left_pose << 0.5, 0.8, 1.9, 0.0, 0.3, 1.7;
  right_pose << 0.5, -0.8, 1.9, 0.0, 0.3, -1.7;
  truth << 0.1, 1.6, -1.5, -1.6, 0.02, -1.57;
  guess = truth;
  guess[0] += 0.2;
  guess[5] += 0.03;
  description.lidars = {{"lidar_left", FromXyzRpy(left_pose)}, {"lidar_right", FromXyzRpy(right_pose)}};
  description.ground_truth_T_cam_vehicle = FromXyzRpy(truth);
  description.initial_T_cam_vehicle = FromXyzRpy(guess);
  description.initial_guess_source = "test: truth moved by 0.2 m and 0.03 rad";

  const fs::path folder = ScratchDir(name) / "drive";
  NativeDriveWriter writer(folder, description);
  std::vector<double> times;
  std::vector<Eigen::Isometry3d> poses;
  const double t0 = 1000.0;
  for (int i = 0; i <= frames * 10 + 10; ++i) {  // 100 Hz, from 0.05 s before the first frame
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() << 10.0 * (i * 0.01 - 0.05), 0.0, 0.0;
    times.push_back(t0 - 0.05 + i * 0.01);
    poses.push_back(T);
  }
  writer.SetTrajectory(Trajectory(times, poses));
  std::uniform_int_distribution<int> grey(0, 255);
  for (int i = 0; i < frames; ++i) {
    cv::Mat image(48, 64, CV_8U), partner(48, 64, CV_8U);
    // One pixel after the other: forEach runs on several threads, and the generator is one.
    for (cv::Mat* picture : {&image, &partner}) {
      for (auto it = picture->begin<uchar>(); it != picture->end<uchar>(); ++it) {
        *it = static_cast<uchar>(grey(Random()));
      }
    }
    writer.AddFrame(i, t0 + 0.1 * i, image, partner);
    for (std::size_t lidar = 0; lidar < 2; ++lidar) {
      LidarScan scan;
      for (int k = 0; k < 500; ++k) {
        scan.points_lidar.emplace_back(0.01F * k, -3.0F, -1.9F);
        scan.intensity.push_back(static_cast<float>(k % 7));
        if (lidar == 0) scan.time_offset_s.push_back(1e-4F * static_cast<float>(k));
      }
      writer.AddScan(lidar, t0 + 0.1 * i + 0.02 * static_cast<double>(lidar + 1), scan,
                     /*pcd=*/lidar == 1);
    }
  }
  return writer.Finish();
}

}  // namespace roadcalib::test
