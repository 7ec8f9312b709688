#include "calib/io/native_drive.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "calib/io/input_error.h"
#include "calib/io/kitti_common.h"
#include "calib/io/output_folder.h"
#include "calib/io/yaml_field.h"
#include "render/common/angles.h"
#include "render/geometry/rigid_transform.h"

namespace roadcalib {
namespace {

namespace fs = std::filesystem;
constexpr int kFormatVersion = 1;

std::string FormatDouble(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

std::string FormatTimestamp(double t_s) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.9f", t_s);
  return text;
}

void EmitTransform(YAML::Emitter& out, const Eigen::Isometry3d& T) {
  out << YAML::BeginMap << YAML::Key << "matrix" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (int k = 0; k < 16; ++k) out << FormatDouble(T.matrix()(k / 4, k % 4));
  out << YAML::EndSeq;
  const Vector6d v = ToXyzRpy(T);
  std::ostringstream comment;
  comment.precision(6);
  comment << "xyz_m " << v[0] << " " << v[1] << " " << v[2] << ", rpy_deg " << v[3] * kRadToDeg
          << " " << v[4] * kRadToDeg << " " << v[5] * kRadToDeg;
  out << YAML::Comment(comment.str()) << YAML::EndMap;
}

std::ifstream OpenList(const fs::path& file, const char* what) {
  std::ifstream in(file);
  if (!in) throw InputError(file, std::string(what) + " file is missing or unreadable");
  return in;
}

// Lines that are neither blank nor comments, with their line numbers.
std::vector<std::pair<int, std::string>> DataLines(std::ifstream& in) {
  std::vector<std::pair<int, std::string>> lines;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    lines.emplace_back(number, line);
  }
  return lines;
}

Trajectory ReadPoses(const fs::path& file) {
  std::ifstream in = OpenList(file, "poses");
  std::vector<double> times;
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& [number, line] : DataLines(in)) {
    std::istringstream fields(line);
    double t, x, y, z, qx, qy, qz, qw;
    std::string rest;
    if (!(fields >> t >> x >> y >> z >> qx >> qy >> qz >> qw) || (fields >> rest)) {
      throw InputError(file, "line " + std::to_string(number) +
                                 " is not 'timestamp tx ty tz qx qy qz qw'");
    }
    const Eigen::Quaterniond q(qw, qx, qy, qz);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      throw InputError(file, "line " + std::to_string(number) + ": quaternion is not unit length");
    }
    if (!times.empty() && !(t > times.back())) {
      throw InputError(file, "timestamps out of order at line " + std::to_string(number));
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q.normalized().toRotationMatrix();
    T.translation() << x, y, z;
    times.push_back(t);
    poses.push_back(T);
  }
  return Trajectory(std::move(times), std::move(poses));
}

// A path the drive's files name, which must stay inside the drive's folder: an absolute path or
// one through ".." would read whatever the file's author chose.
bool StaysInside(const std::string& relative) {
  const fs::path path = fs::path(relative).lexically_normal();
  return !relative.empty() && path.is_relative() && !path.has_root_name() &&
         (path.empty() || *path.begin() != "..");
}

fs::path InsideDrive(const fs::path& folder, const YamlField& field) {
  const std::string relative = field.Text();
  if (!StaysInside(relative)) field.Fail("'" + relative + "' lies outside the drive's folder");
  return folder / relative;
}

fs::path ResolveExisting(const fs::path& folder, const std::string& relative,
                         const fs::path& list_file, int line) {
  if (!StaysInside(relative)) {
    throw InputError(list_file, "line " + std::to_string(line) + " names '" + relative +
                                    "', which lies outside the drive's folder");
  }
  const fs::path path = folder / relative;
  if (!fs::exists(path)) {
    throw InputError(path, "listed at line " + std::to_string(line) + " of " + list_file.string() +
                               " but missing");
  }
  return path;
}

}  // namespace

bool IsNativeDrive(const fs::path& folder) {
  return fs::is_regular_file(folder / kNativeManifestName);
}

Drive LoadNativeDrive(const fs::path& folder, const DriveLoadOptions& options) {
  if (!fs::is_directory(folder)) throw InputError(folder, "drive folder does not exist");
  const fs::path manifest_file = folder / kNativeManifestName;
  if (!fs::is_regular_file(manifest_file)) throw InputError(manifest_file, "manifest is missing");
  const YamlField manifest = YamlField::Load(manifest_file);
  if (const int version = manifest["roadcalib_drive"].WholeNumber(1);
      version != kFormatVersion) {
    manifest["roadcalib_drive"].Fail("format version " + std::to_string(version) +
                                     " is not supported (expected " +
                                     std::to_string(kFormatVersion) + ")");
  }

  Drive drive;
  drive.source = folder;
  drive.format = DriveFormat::kNative;
  drive.name = manifest["name"].Text();
  const YamlField camera = manifest["camera"];
  drive.camera_name = camera["name"].Text();
  PinholeCamera& model = drive.stereo.camera;
  model.width = camera["width"].WholeNumber(1);
  model.height = camera["height"].WholeNumber(1);
  model.fx = camera["fx"].Number();
  model.fy = camera["fy"].Number();
  model.cx = camera["cx"].Number();
  model.cy = camera["cy"].Number();
  if (const std::string problem = model.Problem(); !problem.empty()) camera.Fail(problem);
  drive.partner_name = camera["partner"]["name"].Text();
  drive.stereo.partner_x_m = camera["partner"]["x_m"].Number();
  if (drive.stereo.partner_x_m == 0.0) camera["partner"]["x_m"].Fail("baseline must not be 0");

  const YamlField lidars = manifest["lidars"];
  if (!lidars.IsList() || lidars.size() == 0) lidars.Fail("expected a list of LiDARs");
  std::map<std::string, std::size_t> lidar_index;
  std::vector<bool> point_time;
  for (std::size_t i = 0; i < lidars.size(); ++i) {
    const YamlField lidar = lidars[i];
    drive.lidars.push_back({lidar["name"].Text(), lidar["T_vehicle_lidar"].RigTransform()});
    point_time.push_back(lidar.Has("point_time") && lidar["point_time"].Flag());
    if (!lidar_index.emplace(drive.lidars.back().name, i).second) {
      lidar["name"].Fail("LiDAR name '" + drive.lidars.back().name + "' is used twice");
    }
  }
  drive.initial_T_cam_vehicle = manifest["initial_guess"]["T_cam_vehicle"].RigTransform();
  drive.initial_guess_source = manifest["initial_guess"].Has("source")
                                   ? manifest["initial_guess"]["source"].Text()
                                   : "drive manifest";
  if (manifest.Has("ground_truth")) {
    drive.ground_truth_T_cam_vehicle = manifest["ground_truth"]["T_cam_vehicle"].RigTransform();
  }
  drive.lidar_azimuth_deg = options.lidar_azimuth_deg;

  drive.trajectory_file = InsideDrive(folder, manifest["poses"]);
  try {
    drive.trajectory = ReadPoses(drive.trajectory_file);
  } catch (const std::invalid_argument& error) {
    throw InputError(drive.trajectory_file, error.what());
  }
  if (manifest.Has("poses_end_tolerance_s")) {
    const double tolerance = manifest["poses_end_tolerance_s"].Number();
    if (!(tolerance >= 0.0 && tolerance <= 1.0)) {
      manifest["poses_end_tolerance_s"].Fail("expected 0 to 1 seconds");
    }
    drive.trajectory.set_end_tolerance_s(tolerance);
  }

  const fs::path frames_file = InsideDrive(folder, manifest["frames"]);
  std::ifstream frames_in = OpenList(frames_file, "frame list");
  for (const auto& [number, line] : DataLines(frames_in)) {
    std::istringstream fields(line);
    StereoFrame frame;
    std::string image, partner, rest;
    if (!(fields >> frame.frame_index >> frame.timestamp_s >> image >> partner) ||
        (fields >> rest)) {
      throw InputError(frames_file, "line " + std::to_string(number) +
                                        " is not 'frame_index timestamp image partner_image'");
    }
    frame.image = ResolveExisting(folder, image, frames_file, number);
    frame.partner_image = ResolveExisting(folder, partner, frames_file, number);
    drive.frames.push_back(frame);
  }

  const fs::path scans_file = InsideDrive(folder, manifest["scans"]);
  std::ifstream scans_in = OpenList(scans_file, "scan list");
  for (const auto& [number, line] : DataLines(scans_in)) {
    std::istringstream fields(line);
    ScanRecord scan;
    std::string lidar_name, file, rest;
    if (!(fields >> scan.timestamp_s >> lidar_name >> file) || (fields >> rest)) {
      throw InputError(scans_file, "line " + std::to_string(number) +
                                       " is not 'timestamp lidar_name file'");
    }
    const auto found = lidar_index.find(lidar_name);
    if (found == lidar_index.end()) {
      throw InputError(scans_file, "line " + std::to_string(number) + " names LiDAR '" +
                                       lidar_name + "', which the manifest does not list");
    }
    scan.frame_index = static_cast<int>(drive.scans.size());
    scan.lidar_index = found->second;
    scan.file = ResolveExisting(folder, file, scans_file, number);
    scan.format = scan.file.extension() == ".pcd" ? ScanFileFormat::kPcd
                  : point_time[found->second]      ? ScanFileFormat::kBinXyzit
                                                   : ScanFileFormat::kBinXyzi;
    drive.scans.push_back(scan);
  }

  if (options.camera == 1) {
    // The partner becomes the calibrated camera: p_partner = p_cam - (partner_x, 0, 0).
    Eigen::Isometry3d T_partner_cam = Eigen::Isometry3d::Identity();
    T_partner_cam.translation().x() = -drive.stereo.partner_x_m;
    std::swap(drive.camera_name, drive.partner_name);
    drive.stereo.partner_x_m = -drive.stereo.partner_x_m;
    for (StereoFrame& frame : drive.frames) std::swap(frame.image, frame.partner_image);
    drive.initial_T_cam_vehicle = T_partner_cam * drive.initial_T_cam_vehicle;
    if (drive.ground_truth_T_cam_vehicle) {
      drive.ground_truth_T_cam_vehicle = T_partner_cam * *drive.ground_truth_T_cam_vehicle;
    }
  } else if (options.camera != 0) {
    throw InputError(manifest_file, "camera " + std::to_string(options.camera) +
                                        " does not exist: a native drive has cameras 0 (" +
                                        drive.camera_name + ") and 1 (" + drive.partner_name +
                                        ")");
  }
  if (options.frames) SelectFrames(*options.frames, &drive);
  ValidateDrive(drive);
  drive.LoadImage(drive.frames.front());  // the image size must match the manifest's
  return drive;
}

NativeDriveWriter::NativeDriveWriter(fs::path folder, const Drive& description, bool overwrite)
    : folder_(std::move(folder)), description_(description) {
  description_.frames.clear();
  description_.scans.clear();
  // The output rule (calib/io/output_folder.h): a folder that holds a drive (or files roadcalib
  // did not write) is refused unless `overwrite`, and even then only the drive's own files are
  // replaced, those an earlier drive written there left over removed.
  OutputFolderOptions options;
  options.command = "simulate";
  options.overwrite = overwrite;
  output_ = std::make_unique<OutputFolder>(folder_, options);
  staging_ = output_->Stage();
  fs::create_directories(staging_ / "images" / description_.camera_name);
  fs::create_directories(staging_ / "images" / description_.partner_name);
  for (const LidarSensor& lidar : description_.lidars) {
    fs::create_directories(staging_ / "scans" / lidar.name);
  }
  lidar_point_time_.assign(description_.lidars.size(), -1);
}

NativeDriveWriter::~NativeDriveWriter() = default;  // an unfinished run's staging goes with output_

void NativeDriveWriter::AddFrame(int frame_index, double timestamp_s, const cv::Mat& image,
                                 const cv::Mat& partner_image) {
  const PinholeCamera& camera = description_.stereo.camera;
  for (const cv::Mat* m : {&image, &partner_image}) {
    if (m->cols != camera.width || m->rows != camera.height) {
      throw std::invalid_argument("image of frame " + std::to_string(frame_index) + " is " +
                                  std::to_string(m->cols) + "x" + std::to_string(m->rows) +
                                  ", the camera model " + std::to_string(camera.width) + "x" +
                                  std::to_string(camera.height));
    }
  }
  const std::string name = KittiFrameName(frame_index, 6) + ".png";
  const std::string image_path = "images/" + description_.camera_name + "/" + name;
  const std::string partner_path = "images/" + description_.partner_name + "/" + name;
  if (!cv::imwrite((staging_ / image_path).string(), image) ||
      !cv::imwrite((staging_ / partner_path).string(), partner_image)) {
    throw InputError(staging_ / image_path, "could not write the image");
  }
  frame_lines_.push_back(std::to_string(frame_index) + " " + FormatTimestamp(timestamp_s) + " " +
                         image_path + " " + partner_path);
}

void NativeDriveWriter::AddScan(std::size_t lidar_index, double timestamp_s, const LidarScan& scan,
                                bool pcd) {
  const LidarSensor& lidar = description_.lidars.at(lidar_index);
  const int has_time = scan.HasPointTime() ? 1 : 0;
  int& known = lidar_point_time_[lidar_index];
  if (!pcd) {
    if (known >= 0 && known != has_time) {
      throw std::invalid_argument("LiDAR " + lidar.name +
                                  ": scans with and without per-point time mixed in one drive");
    }
    known = has_time;
  }
  const std::string name = KittiFrameName(static_cast<int>(scan_count_++), 6);
  const std::string path = "scans/" + lidar.name + "/" + name + (pcd ? ".pcd" : ".bin");
  WriteScanFile(scan, staging_ / path,
                pcd ? ScanFileFormat::kPcd
                    : (has_time ? ScanFileFormat::kBinXyzit : ScanFileFormat::kBinXyzi));
  scan_lines_.push_back(FormatTimestamp(timestamp_s) + " " + lidar.name + " " + path);
}

void NativeDriveWriter::AddTruthImage(const std::string& kind, int frame_index,
                                      const cv::Mat& image) {
  const fs::path folder = staging_ / "truth" / kind;
  fs::create_directories(folder);
  const fs::path file = folder / (KittiFrameName(frame_index, 6) + ".png");
  if (!cv::imwrite(file.string(), image)) throw InputError(file, "could not write the image");
}

void NativeDriveWriter::AddSideFile(const std::string& name, const std::string& text) {
  std::ofstream file(staging_ / name, std::ios::trunc);
  file << text;
  if (!file) throw InputError(staging_ / name, "could not write");
}

fs::path TruthImagePath(const Drive& drive, const std::string& kind, int frame_index) {
  return drive.source / "truth" / kind / (KittiFrameName(frame_index, 6) + ".png");
}

void NativeDriveWriter::SetTrajectory(const Trajectory& trajectory) {
  description_.trajectory = trajectory;
}

fs::path NativeDriveWriter::Finish() {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "roadcalib_drive" << YAML::Value << kFormatVersion;
  out << YAML::Key << "name" << YAML::Value << description_.name;
  const PinholeCamera& camera = description_.stereo.camera;
  out << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << description_.camera_name;
  out << YAML::Key << "width" << YAML::Value << camera.width;
  out << YAML::Key << "height" << YAML::Value << camera.height;
  out << YAML::Key << "fx" << YAML::Value << FormatDouble(camera.fx);
  out << YAML::Key << "fy" << YAML::Value << FormatDouble(camera.fy);
  out << YAML::Key << "cx" << YAML::Value << FormatDouble(camera.cx);
  out << YAML::Key << "cy" << YAML::Value << FormatDouble(camera.cy);
  out << YAML::Key << "partner" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << description_.partner_name;
  out << YAML::Key << "x_m" << YAML::Value << FormatDouble(description_.stereo.partner_x_m);
  out << YAML::EndMap << YAML::EndMap;
  out << YAML::Key << "lidars" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < description_.lidars.size(); ++i) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << description_.lidars[i].name;
    out << YAML::Key << "point_time" << YAML::Value << (lidar_point_time_[i] == 1);
    out << YAML::Key << "T_vehicle_lidar" << YAML::Value;
    EmitTransform(out, description_.lidars[i].T_vehicle_lidar);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "initial_guess" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "source" << YAML::Value << description_.initial_guess_source;
  out << YAML::Key << "T_cam_vehicle" << YAML::Value;
  EmitTransform(out, description_.initial_T_cam_vehicle);
  out << YAML::EndMap;
  if (description_.ground_truth_T_cam_vehicle) {
    out << YAML::Key << "ground_truth" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "T_cam_vehicle" << YAML::Value;
    EmitTransform(out, *description_.ground_truth_T_cam_vehicle);
    out << YAML::EndMap;
  }
  out << YAML::Key << "poses" << YAML::Value << "poses.txt";
  if (description_.trajectory.end_tolerance_s() > 0.0) {
    out << YAML::Key << "poses_end_tolerance_s" << YAML::Value
        << description_.trajectory.end_tolerance_s();
  }
  out << YAML::Key << "frames" << YAML::Value << "frames.txt";
  out << YAML::Key << "scans" << YAML::Value << "scans.txt";
  out << YAML::EndMap;

  const auto write_text = [&](const std::string& name, const std::string& header,
                              const std::vector<std::string>& lines) {
    std::ofstream file(staging_ / name, std::ios::trunc);
    file << header << "\n";
    for (const std::string& line : lines) file << line << "\n";
    if (!file) throw InputError(staging_ / name, "could not write");
  };
  std::vector<std::string> pose_lines;
  const Trajectory& trajectory = description_.trajectory;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const Eigen::Isometry3d& T = trajectory.poses()[i];
    const Eigen::Quaterniond q(T.rotation());
    std::string line = FormatTimestamp(trajectory.times_s()[i]);
    for (double v : {T.translation().x(), T.translation().y(), T.translation().z(), q.x(), q.y(),
                     q.z(), q.w()}) {
      line += " " + FormatDouble(v);
    }
    pose_lines.push_back(line);
  }
  write_text("poses.txt", "# timestamp_s tx ty tz qx qy qz qw (T_world_vehicle)", pose_lines);
  write_text("frames.txt", "# frame_index timestamp_s image partner_image", frame_lines_);
  write_text("scans.txt", "# timestamp_s lidar_name file", scan_lines_);
  write_text(kNativeManifestName, "# roadcalib drive manifest (docs/drive-format.md)",
             {out.c_str()});

  // The manifest last: until it is in place the folder does not look like a drive.
  output_->Commit("drive", {kNativeManifestName});
  output_.reset();  // lets go of the lock
  finished_ = true;
  return folder_;
}

fs::path WriteNativeDrive(const Drive& drive, const fs::path& folder, bool overwrite,
                          const ProgressCallback& progress) {
  NativeDriveWriter writer(folder, drive, overwrite);
  const std::size_t total = drive.frames.size() + drive.scans.size();
  std::size_t done = 0;
  for (const StereoFrame& frame : drive.frames) {
    writer.AddFrame(frame.frame_index, frame.timestamp_s, drive.LoadImage(frame),
                    drive.LoadImage(frame, true));
    ReportProgress(progress, "writing frames and scans", ++done, total);
  }
  for (const ScanRecord& scan : drive.scans) {
    writer.AddScan(scan.lidar_index, scan.timestamp_s, drive.LoadScan(scan),
                   scan.format == ScanFileFormat::kPcd);
    ReportProgress(progress, "writing frames and scans", ++done, total);
  }
  writer.SetTrajectory(drive.trajectory);
  return writer.Finish();
}

}  // namespace roadcalib
