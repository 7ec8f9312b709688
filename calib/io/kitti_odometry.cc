#include "calib/io/kitti_odometry.h"

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <vector>

#include "calib/io/input_error.h"
#include "calib/io/plausibility.h"
#include "calib/io/key_value_file.h"
#include "calib/io/kitti_common.h"
#include "render/geometry/rigid_transform.h"

namespace roadcalib {
namespace {

constexpr int kNameDigits = 6;

std::vector<double> ReadTimes(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "times file is missing or unreadable");
  std::vector<double> times;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    double t = 0.0;
    std::string rest;
    if (!(fields >> t) || (fields >> rest)) {
      throw InputError(file, "line " + std::to_string(times.size() + 1) + " is not one number");
    }
    if (!times.empty() && !(t > times.back())) {
      throw InputError(file, "timestamps out of order at line " + std::to_string(times.size() + 1));
    }
    times.push_back(t);
  }
  return times;
}

Eigen::Isometry3d RigidFromRows(const Eigen::Matrix<double, 3, 4>& rows,
                                const std::filesystem::path& file, const std::string& what) {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  matrix.topRows<3>() = rows;
  Eigen::Isometry3d T;
  if (!TryMakeIsometry(matrix, &T)) throw InputError(file, what + " is not a rigid transform");
  if (const std::string problem = RigTransformProblem(T); !problem.empty()) {
    throw InputError(file, what + ": " + problem);
  }
  return T;
}

std::vector<Eigen::Isometry3d> ReadPoses(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw InputError(file, "poses file is missing (give one with --poses FILE)");
  }
  std::vector<Eigen::Isometry3d> poses;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream fields(line);
    Eigen::Matrix<double, 3, 4> rows;
    for (int k = 0; k < 12; ++k) {
      if (!(fields >> rows(k / 4, k % 4))) {
        throw InputError(file, "line " + std::to_string(poses.size() + 1) +
                                   " does not hold 12 numbers (a 3x4 pose)");
      }
    }
    poses.push_back(RigidFromRows(rows, file, "line " + std::to_string(poses.size() + 1)));
  }
  return poses;
}

}  // namespace

bool IsKittiOdometrySequence(const std::filesystem::path& folder) {
  return std::filesystem::is_regular_file(folder / "calib.txt") &&
         std::filesystem::is_regular_file(folder / "times.txt");
}

Drive LoadKittiOdometrySequence(const std::filesystem::path& sequence_folder,
                                const DriveLoadOptions& options) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(sequence_folder)) {
    throw InputError(sequence_folder, "sequence folder does not exist");
  }
  const KeyValueFile calib = KeyValueFile::Read(sequence_folder / "calib.txt");
  KittiProjections P;
  for (int i = 0; i < 4; ++i) {
    P[static_cast<std::size_t>(i)] = calib.Matrix("P" + std::to_string(i), 3, 4);
  }
  const Eigen::Isometry3d T_cam0_velo = RigidFromRows(calib.Matrix("Tr", 3, 4), calib.file(), "Tr");

  const std::vector<double> times = ReadTimes(sequence_folder / "times.txt");
  const fs::path poses_file =
      options.poses_file.empty()
          ? sequence_folder.parent_path().parent_path() / "poses" /
                (sequence_folder.filename().string() + ".txt")
          : options.poses_file;
  const std::vector<Eigen::Isometry3d> T_world_cam0 = ReadPoses(poses_file);
  if (T_world_cam0.size() != times.size()) {
    throw InputError(poses_file, "holds " + std::to_string(T_world_cam0.size()) +
                                     " poses but times.txt lists " + std::to_string(times.size()) +
                                     " frames");
  }

  const int camera = options.camera;
  // The image size is only known from the first image; check the camera number first.
  KittiCameraChoice choice = ChooseKittiCamera(P, camera, 0, 0, calib.file());
  const fs::path image_dir = sequence_folder / ("image_" + std::to_string(camera));
  const fs::path partner_dir = sequence_folder / ("image_" + std::to_string(camera ^ 1));
  Drive drive;
  drive.name = "sequence " + sequence_folder.filename().string();
  drive.source = sequence_folder;
  drive.format = DriveFormat::kKittiOdometry;
  drive.lidars.push_back({"velodyne", Eigen::Isometry3d::Identity()});
  drive.lidar_azimuth_deg = options.lidar_azimuth_deg;
  drive.trajectory_file = poses_file;

  std::vector<Eigen::Isometry3d> T_world_vehicle;
  for (std::size_t i = 0; i < times.size(); ++i) {
    T_world_vehicle.push_back(T_world_cam0[i] * T_cam0_velo);
    const int number = static_cast<int>(i);
    const std::string name = KittiFrameName(number, kNameDigits);
    const fs::path image = image_dir / (name + ".png");
    if (fs::exists(image)) {
      const fs::path partner = partner_dir / (name + ".png");
      if (!fs::exists(partner)) throw InputError(partner, "stereo partner image is missing");
      drive.frames.push_back({number, times[i], image, partner});
    }
    const fs::path scan = sequence_folder / "velodyne" / (name + ".bin");
    if (fs::exists(scan)) drive.scans.push_back({number, 0, times[i], scan, ScanFileFormat::kBinXyzi, 0.0,
                                               options.kitti_elevation_correction_deg});
  }
  drive.trajectory = Trajectory(times, std::move(T_world_vehicle));
  if (drive.frames.empty()) throw InputError(image_dir, "no images of camera " + std::to_string(camera));

  const cv::Mat first = cv::imread(drive.frames.front().image.string(), cv::IMREAD_GRAYSCALE);
  if (first.empty()) throw InputError(drive.frames.front().image, "not a readable image");
  choice.stereo.camera.width = first.cols;
  choice.stereo.camera.height = first.rows;
  drive.camera_name = "cam" + std::to_string(choice.camera);
  drive.partner_name = "cam" + std::to_string(choice.partner);
  drive.stereo = choice.stereo;
  drive.ground_truth_T_cam_vehicle = choice.T_cam_rect0 * T_cam0_velo;
  drive.initial_T_cam_vehicle = *drive.ground_truth_T_cam_vehicle;
  drive.initial_guess_source = "KITTI calibration (the ground truth; perturb it to test)";

  if (options.frames) SelectFrames(*options.frames, &drive);
  ValidateDrive(drive);
  return drive;
}

}  // namespace roadcalib
