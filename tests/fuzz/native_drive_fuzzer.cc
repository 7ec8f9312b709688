// roadcalib's native drive folder (docs/drive-format.md): LoadNativeDrive. The input holds the
// folder's text files, each after a line "==> NAME <==" for NAME drive.yaml, poses.txt,
// frames.txt or scans.txt (text before the first such line is drive.yaml; a file the input
// does not give is absent). The images and scans they may list are made once: 64x48 grey
// images/cam_{left,right}/00000{0,1,2}.png and one-point scans/lidar_{left,right}/00000{0..5}
// as .bin and .pcd.
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "calib/io/kitti_common.h"
#include "calib/io/native_drive.h"
#include "calib/io/scan_file.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

namespace fs = std::filesystem;
using namespace roadcalib;

constexpr const char* kTextFiles[] = {kNativeManifestName, "poses.txt", "frames.txt", "scans.txt"};

fs::path MakeFolder() {
  fs::path folder = fuzz::ScratchDir() / "drive";
  const cv::Mat grey(48, 64, CV_8U, cv::Scalar(128));
  for (const char* camera : {"cam_left", "cam_right"}) {
    fs::create_directories(folder / "images" / camera);
    for (int i = 0; i < 3; ++i) {
      cv::imwrite((folder / "images" / camera / (KittiFrameName(i, 6) + ".png")).string(), grey);
    }
  }
  LidarScan scan;
  scan.points_lidar = {Eigen::Vector3f(1.0F, 2.0F, 3.0F)};
  scan.intensity = {0.5F};
  scan.time_offset_s = {0.01F};
  for (const char* lidar : {"lidar_left", "lidar_right"}) {
    fs::create_directories(folder / "scans" / lidar);
    for (int i = 0; i < 6; ++i) {
      const fs::path stem = folder / "scans" / lidar / KittiFrameName(i, 6);
      WriteScanFile(scan, stem.string() + ".bin", ScanFileFormat::kBinXyzit);
      WriteScanFile(scan, stem.string() + ".pcd", ScanFileFormat::kPcd);
    }
  }
  return folder;
}

// The input's sections by file name.
std::map<std::string, std::string> Sections(const std::string& input) {
  std::map<std::string, std::string> sections;
  std::string* current = &sections[kNativeManifestName];
  std::istringstream lines(input);
  std::string line;
  while (std::getline(lines, line)) {
    const std::string open = "==> ", close = " <==";
    if (line.size() > open.size() + close.size() && line.compare(0, open.size(), open) == 0 &&
        line.compare(line.size() - close.size(), close.size(), close) == 0) {
      current = &sections[line.substr(open.size(), line.size() - open.size() - close.size())];
    } else {
      *current += line + "\n";
    }
  }
  return sections;
}

// The format's paths are relative to the folder: an accepted drive reads nothing outside it.
void RequireInside(const fs::path& file, const fs::path& folder) {
  const fs::path inside = file.lexically_normal().lexically_relative(folder.lexically_normal());
  fuzz::Require(!inside.empty() && *inside.begin() != "..",
                "the drive lists " + file.string() + ", outside its folder");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path folder = MakeFolder();
  const std::map<std::string, std::string> sections =
      Sections(std::string(reinterpret_cast<const char*>(data), size));
  for (const char* name : kTextFiles) {
    fs::remove(folder / name);
    if (const auto found = sections.find(name); found != sections.end()) {
      fuzz::WriteFile(folder / name, found->second);
    }
  }
  fuzz::ParseOrReject([&] {
    const Drive drive = LoadNativeDrive(folder, DriveLoadOptions{});
    fuzz::RequireFiniteDrive(drive);
    RequireInside(drive.trajectory_file, folder);
    for (const StereoFrame& frame : drive.frames) {
      RequireInside(frame.image, folder);
      RequireInside(frame.partner_image, folder);
    }
    for (const ScanRecord& scan : drive.scans) RequireInside(scan.file, folder);
  });
  return 0;
}
