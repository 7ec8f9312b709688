#include "calib/io/kitti_raw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "calib/io/input_error.h"
#include "calib/io/plausibility.h"
#include "calib/io/key_value_file.h"
#include "calib/io/kitti_common.h"
#include "render/geometry/rigid_transform.h"

namespace roadcalib {
namespace {

constexpr int kNameDigits = 10;
constexpr double kEarthRadiusM = 6378137.0;  // the devkit's Mercator radius

// Days from 1970-01-01 to the given civil date (proleptic Gregorian).
long DaysFromCivil(long year, long month, long day) {
  year -= month <= 2 ? 1 : 0;
  const long era = (year >= 0 ? year : year - 399) / 400;
  const long year_of_era = year - era * 400;
  const long day_of_year = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const long day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + day_of_era - 719468;
}

// One time per line; a blank line inside the file is a sample the recording lost (drive 0009's
// scanner dropped four), kept as NaN so that line i still belongs to frame i.
std::vector<double> ReadTimestamps(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "timestamps file is missing or unreadable");
  std::vector<double> times;
  double last = -std::numeric_limits<double>::infinity();
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      times.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    double t = 0.0;
    if (!ParseKittiTimestamp(line, &t)) {
      throw InputError(file, "line " + std::to_string(times.size() + 1) + " ('" + line +
                                 "') is not a timestamp YYYY-MM-DD HH:MM:SS.fff");
    }
    if (!(t > last)) {
      throw InputError(file, "timestamps out of order at line " + std::to_string(times.size() + 1));
    }
    last = t;
    times.push_back(t);
  }
  while (!times.empty() && std::isnan(times.back())) times.pop_back();  // trailing blank lines
  return times;
}

// The time of sample i, which must exist (its data file does).
double TimeOf(const std::vector<double>& times, std::size_t i, const std::filesystem::path& file,
              const std::filesystem::path& data) {
  if (i >= times.size() || std::isnan(times[i])) {
    throw InputError(file, "has no time for " + data.filename().string() + " (line " +
                               std::to_string(i + 1) + ")");
  }
  return times[i];
}

// Each frame's exposure: its scan's stamp (the scanner triggers the cameras), or, where the scan
// lost its stamp, the camera's own less the drive's median delay between the two.
std::vector<double> ExposureTimes(const std::vector<double>& camera_times,
                                  const std::vector<double>& scan_times) {
  std::vector<double> delays;
  for (std::size_t i = 0; i < camera_times.size() && i < scan_times.size(); ++i) {
    if (!std::isnan(camera_times[i]) && !std::isnan(scan_times[i])) {
      delays.push_back(camera_times[i] - scan_times[i]);
    }
  }
  double delay = 0.0;
  if (!delays.empty()) {
    std::nth_element(delays.begin(), delays.begin() + static_cast<long>(delays.size() / 2),
                     delays.end());
    delay = delays[delays.size() / 2];
  }
  std::vector<double> times = camera_times;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const bool scanned = i < scan_times.size() && !std::isnan(scan_times[i]);
    times[i] = scanned ? scan_times[i] : camera_times[i] - delay;
  }
  return times;
}

constexpr double kVelodynePeriodS = 0.1;  // the HDL-64E at 10 Hz, when the drive does not say

// The sweep's period: the mean of end - start over the scans.
double MeanSweepPeriod(const std::filesystem::path& start_file,
                       const std::filesystem::path& end_file, std::size_t count) {
  const std::vector<double> starts = ReadTimestamps(start_file);
  const std::vector<double> ends = ReadTimestamps(end_file);
  if (starts.size() != count || ends.size() != count) {
    throw InputError(starts.size() != count ? start_file : end_file,
                     "lists a different number of samples than the scans: not a sync drive");
  }
  double sum = 0.0;
  int sweeps = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (std::isnan(starts[i]) || std::isnan(ends[i])) continue;
    sum += ends[i] - starts[i];
    ++sweeps;
  }
  const double period = sweeps > 0 ? sum / sweeps : 0.0;
  if (!(period > 0.01 && period < 1.0)) {
    throw InputError(end_file, "sweeps last " + std::to_string(period) +
                                   " s on average: not a spinning LiDAR's start and end times");
  }
  return period;
}

Eigen::Isometry3d RigidFromKeys(const KeyValueFile& calib) {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  matrix.topLeftCorner<3, 3>() = calib.Matrix("R", 3, 3);
  matrix.topRightCorner<3, 1>() = calib.Matrix("T", 3, 1);
  Eigen::Isometry3d T;
  if (!TryMakeIsometry(matrix, &T)) throw InputError(calib.file(), "R is not a rotation matrix");
  if (const std::string problem = RigTransformProblem(T); !problem.empty()) {
    throw InputError(calib.file(), "R, T: " + problem);
  }
  return T;
}

// One OXTS sample: its first six numbers, and its velocity in the heading's level frame (vf, vl,
// vu: the 9th to 11th numbers, m/s; forward and left parallel to the earth's surface, up
// perpendicular to it, as the devkit's dataformat.txt defines them) when `with_velocity`.
struct OxtsSample {
  double latitude_deg = 0, longitude_deg = 0, altitude_m = 0, roll = 0, pitch = 0, yaw = 0;
  Eigen::Vector3d level_velocity = Eigen::Vector3d::Zero();
};

OxtsSample ReadOxtsSample(const std::filesystem::path& file, bool with_velocity) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "OXTS file is missing or unreadable");
  OxtsSample sample;
  if (!(in >> sample.latitude_deg >> sample.longitude_deg >> sample.altitude_m >> sample.roll >>
        sample.pitch >> sample.yaw)) {
    throw InputError(file, "expected lat lon alt roll pitch yaw as the first six numbers");
  }
  if (!(std::abs(sample.latitude_deg) < 90.0) || !(std::abs(sample.longitude_deg) <= 180.0)) {
    throw InputError(file, "latitude " + std::to_string(sample.latitude_deg) + " and longitude " +
                               std::to_string(sample.longitude_deg) +
                               " degrees: expected -90 < lat < 90 and -180 <= lon <= 180");
  }
  if (!std::isfinite(sample.altitude_m) || !std::isfinite(sample.roll) ||
      !std::isfinite(sample.pitch) || !std::isfinite(sample.yaw)) {
    throw InputError(file, "altitude, roll, pitch and yaw must be finite numbers");
  }
  if (!with_velocity) return sample;
  double skipped = 0.0;
  in >> skipped >> skipped;  // vn, ve
  Eigen::Vector3d& velocity = sample.level_velocity;
  if (!(in >> velocity.x() >> velocity.y() >> velocity.z()) || !velocity.allFinite()) {
    throw InputError(file, "expected vf vl vu as the 9th to 11th numbers");
  }
  constexpr double kFastestCarMps = 100.0;
  if (velocity.norm() > kFastestCarMps) {
    throw InputError(file, "a velocity of " + std::to_string(velocity.norm()) +
                               " m/s is not a car's");
  }
  return sample;
}

// A sample as a pose in the Mercator frame of the devkit (x east, y north, z up).
Eigen::Isometry3d MercatorPose(const OxtsSample& sample, double mercator_scale) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << mercator_scale * sample.longitude_deg * M_PI * kEarthRadiusM / 180.0,
      mercator_scale * kEarthRadiusM *
          std::log(std::tan((90.0 + sample.latitude_deg) * M_PI / 360.0)),
      sample.altitude_m;
  T.linear() = RotationFromRpy(sample.roll, sample.pitch, sample.yaw);
  return T;
}

// Positions by integrating the OXTS's velocity (trapezoids), from the first pose's position:
// over the seconds between an image and the sweeps that map its road they agree with the
// attitude, which the GPS-blended positions do not (docs/real-roads.md). `world_velocities` are
// in the trajectory's world (WorldVelocity). `keep_height` keeps each pose's own height (the
// altitude) and integrates the other two axes only.
void IntegrateVelocity(const std::vector<double>& times,
                       const std::vector<Eigen::Vector3d>& world_velocities, bool keep_height,
                       std::vector<Eigen::Isometry3d>* poses) {
  if (poses->empty()) return;  // the trajectory's own check names the missing samples
  Eigen::Vector3d position = poses->front().translation();
  for (std::size_t i = 1; i < poses->size(); ++i) {
    Eigen::Isometry3d& pose = (*poses)[i];
    position += 0.5 * (world_velocities[i - 1] + world_velocities[i]) * (times[i] - times[i - 1]);
    if (keep_height) position.z() = pose.translation().z();
    pose.translation() = position;
  }
}

// A sample's velocity in the trajectory's world (the first sample's frame, T_mercator_world).
// vf and vl lie along the earth's surface and vu is perpendicular to it, so the heading alone
// turns them into the level Mercator frame: turned by the whole attitude, as if they were the
// body's, the path would climb by the car's pitch less than it does (drive 0013's altitude rises
// 0.9 m over 136 m with the car pitched 0.26 degree nose down, and such a path is flat), and the
// camera's own motion then lies half a degree above the odometry's at KITTI's calibration
// (experiment travel).
Eigen::Vector3d WorldVelocity(const OxtsSample& sample,
                              const Eigen::Isometry3d& T_mercator_world) {
  return T_mercator_world.linear().transpose() *
         (Eigen::AngleAxisd(sample.yaw, Eigen::Vector3d::UnitZ()) * sample.level_velocity);
}

}  // namespace

bool ParseKittiTimestamp(const std::string& text, double* seconds) {
  int year = 0, month = 0, day = 0, hour = 0, minute = 0;
  double second = 0.0;
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%d-%d-%d %d:%d:%lf%n", &year, &month, &day, &hour, &minute,
                  &second, &consumed) != 6) {
    return false;
  }
  if (text.find_first_not_of(" \t\r", static_cast<std::size_t>(consumed)) != std::string::npos ||
      month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 ||
      !(second >= 0.0 && second < 61.0)) {
    return false;
  }
  *seconds = static_cast<double>(DaysFromCivil(year, month, day)) * 86400.0 + hour * 3600.0 +
             minute * 60.0 + second;
  return true;
}

bool IsKittiRawDrive(const std::filesystem::path& folder) {
  return std::filesystem::is_directory(folder / "oxts") &&
         std::filesystem::is_directory(folder / "velodyne_points");
}

Drive LoadKittiRawDrive(const std::filesystem::path& drive_folder,
                        const DriveLoadOptions& options) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(drive_folder)) throw InputError(drive_folder, "drive folder does not exist");
  const fs::path date_folder = drive_folder.parent_path();
  const KeyValueFile cam_to_cam = KeyValueFile::Read(date_folder / "calib_cam_to_cam.txt");
  const KeyValueFile velo_to_cam = KeyValueFile::Read(date_folder / "calib_velo_to_cam.txt");
  const KeyValueFile imu_to_velo = KeyValueFile::Read(date_folder / "calib_imu_to_velo.txt");

  KittiProjections P;
  for (int i = 0; i < 4; ++i) {
    P[static_cast<std::size_t>(i)] = cam_to_cam.Matrix("P_rect_0" + std::to_string(i), 3, 4);
  }
  KittiCameraChoice choice = ChooseKittiCamera(P, options.camera, 0, 0, cam_to_cam.file());
  const Eigen::MatrixXd size = cam_to_cam.Matrix("S_rect_0" + std::to_string(choice.camera), 1, 2);
  choice.stereo.camera.width = static_cast<int>(size(0, 0));
  choice.stereo.camera.height = static_cast<int>(size(0, 1));
  Eigen::Matrix4d rect = Eigen::Matrix4d::Identity();
  rect.topLeftCorner<3, 3>() = cam_to_cam.Matrix("R_rect_00", 3, 3);
  Eigen::Isometry3d R_rect_00;
  if (!TryMakeIsometry(rect, &R_rect_00)) {
    throw InputError(cam_to_cam.file(), "R_rect_00 is not a rotation matrix");
  }
  const Eigen::Isometry3d T_cam0_velo = RigidFromKeys(velo_to_cam);
  const Eigen::Isometry3d T_velo_imu = RigidFromKeys(imu_to_velo);

  Drive drive;
  drive.name = drive_folder.filename().string();
  drive.source = drive_folder;
  drive.format = DriveFormat::kKittiRaw;
  drive.camera_name = "cam" + std::to_string(choice.camera);
  drive.partner_name = "cam" + std::to_string(choice.partner);
  drive.stereo = choice.stereo;
  drive.lidars.push_back({"velodyne", T_velo_imu.inverse()});
  drive.ground_truth_T_cam_vehicle = choice.T_cam_rect0 * R_rect_00 * T_cam0_velo * T_velo_imu;
  drive.initial_T_cam_vehicle = *drive.ground_truth_T_cam_vehicle;
  drive.initial_guess_source = "KITTI calibration (the ground truth; perturb it to test)";
  drive.lidar_azimuth_deg = options.lidar_azimuth_deg;

  const fs::path image_dir = drive_folder / ("image_0" + std::to_string(choice.camera));
  const fs::path partner_dir = drive_folder / ("image_0" + std::to_string(choice.partner));
  // The cameras are triggered together, so one clock serves every camera: image_00's when the
  // drive has it (the stereo-consistency check then sees the same poses for both cameras). It
  // counts the frames; their time is their scan's, below.
  const fs::path clock_file = fs::exists(drive_folder / "image_00" / "timestamps.txt")
                                  ? drive_folder / "image_00" / "timestamps.txt"
                                  : image_dir / "timestamps.txt";
  const std::vector<double> frame_times = ReadTimestamps(clock_file);
  // Each sensor on its own clock (the devkit's readme): OXTS samples at oxts/timestamps.txt;
  // a scan at velodyne_points/timestamps.txt, the instant the spinning head faced forward, its
  // points spread over the sweep by azimuth (timestamps_start/end give the sweep's period).
  const fs::path oxts_times_file = drive_folder / "oxts" / "timestamps.txt";
  const std::vector<double> oxts_times = ReadTimestamps(oxts_times_file);
  const auto check_count = [&](const fs::path& file, const std::vector<double>& times) {
    if (times.size() != frame_times.size()) {
      throw InputError(file, "lists a different number of samples than " + clock_file.string() +
                                 ": not a sync drive");
    }
  };
  check_count(oxts_times_file, oxts_times);
  const fs::path velodyne_dir = drive_folder / "velodyne_points";
  // Older copies of a drive lack the scanner's own times: its scans then take image_00's.
  fs::path scan_times_file = clock_file;
  std::vector<double> scan_times = frame_times;
  double sweep_period_s = kVelodynePeriodS;
  if (fs::exists(velodyne_dir / "timestamps.txt")) {
    scan_times_file = velodyne_dir / "timestamps.txt";
    scan_times = ReadTimestamps(scan_times_file);
    check_count(scan_times_file, scan_times);
    if (fs::exists(velodyne_dir / "timestamps_start.txt") &&
        fs::exists(velodyne_dir / "timestamps_end.txt")) {
      sweep_period_s = MeanSweepPeriod(velodyne_dir / "timestamps_start.txt",
                                       velodyne_dir / "timestamps_end.txt", frame_times.size());
    }
  }

  // The cameras are triggered by the scanner as it faces forward (KITTI's sensor setup), so an
  // image was taken at its scan's stamp; image_00's own stamps come about 17 ms later, when the
  // image was received. At 11 m/s that is 19 cm along the road, and a camera posed at the later
  // time sits that much ahead of where it was, and the calibration moves it back to make up for
  // it (docs/frames.md). Without the scanner's stamps, image_00's.
  const std::vector<double> exposure_times = ExposureTimes(frame_times, scan_times);
  const fs::path& exposure_times_file = clock_file;

  std::vector<double> pose_times;
  std::vector<Eigen::Isometry3d> poses;
  std::vector<Eigen::Vector3d> world_velocities;
  const bool with_velocity = options.oxts_positions != OxtsPositions::kGps;
  double mercator_scale = 0.0;
  Eigen::Isometry3d T_mercator_world = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < frame_times.size(); ++i) {
    const int number = static_cast<int>(i);
    const std::string name = KittiFrameName(number, kNameDigits);
    const fs::path oxts_file = drive_folder / "oxts" / "data" / (name + ".txt");
    if (fs::exists(oxts_file)) {
      const OxtsSample sample = ReadOxtsSample(oxts_file, with_velocity);
      if (poses.empty()) {
        mercator_scale = std::cos(sample.latitude_deg * M_PI / 180.0);
        T_mercator_world = MercatorPose(sample, mercator_scale);
      }
      pose_times.push_back(TimeOf(oxts_times, i, oxts_times_file, oxts_file));
      poses.push_back(T_mercator_world.inverse() * MercatorPose(sample, mercator_scale));
      if (with_velocity) world_velocities.push_back(WorldVelocity(sample, T_mercator_world));
    }
    const fs::path image = image_dir / "data" / (name + ".png");
    if (fs::exists(image)) {
      const fs::path partner = partner_dir / "data" / (name + ".png");
      if (!fs::exists(partner)) throw InputError(partner, "stereo partner image is missing");
      drive.frames.push_back(
          {number, TimeOf(exposure_times, i, exposure_times_file, image), image, partner});
    }
    const fs::path scan = velodyne_dir / "data" / (name + ".bin");
    if (fs::exists(scan)) {
      drive.scans.push_back(
          {number, 0, TimeOf(scan_times, i, scan_times_file, scan), scan, ScanFileFormat::kBinXyzi,
           sweep_period_s, options.kitti_elevation_correction_deg});
    }
  }
  drive.trajectory_file = drive_folder / "oxts" / "data";
  if (with_velocity) {
    IntegrateVelocity(pose_times, world_velocities,
                      options.oxts_positions == OxtsPositions::kVelocityHorizontal, &poses);
  }
  try {
    drive.trajectory = Trajectory(std::move(pose_times), std::move(poses));
    // The cameras, the scanner and the OXTS run on their own clocks: the first image and scan
    // may be stamped a little before the first OXTS sample, and a scan's sweep reaches 50 ms
    // beyond its stamp.
    drive.trajectory.set_end_tolerance_s(kVelodynePeriodS);
  } catch (const std::invalid_argument& error) {
    throw InputError(drive.trajectory_file, error.what());
  }
  if (options.frames) SelectFrames(*options.frames, &drive);
  ValidateDrive(drive);
  drive.LoadImage(drive.frames.front());  // the image size must match the calibration's
  return drive;
}

}  // namespace roadcalib
