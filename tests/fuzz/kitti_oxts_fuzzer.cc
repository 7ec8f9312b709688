// KITTI raw OXTS samples (oxts/data/NNNNNNNNNN.txt), which only LoadKittiRawDrive reads: the
// input's first line becomes frame 0's sample and the rest frame 1's, in a two-frame drive made
// once from sample drive 0002 (its calibration and timestamps, blank images of the calibrated
// size, placeholder scans). Loaded with the GPS positions and with the integrated velocity.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "calib/io/key_value_file.h"
#include "calib/io/kitti_common.h"
#include "calib/io/kitti_raw.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

namespace fs = std::filesystem;
using namespace roadcalib;

fs::path MakeDrive() {
  const fs::path sample_date = fs::path(ROADCALIB_SHARED_DATA_DIR) / "kitti_raw" / "2011_09_26";
  const fs::path sample = sample_date / "2011_09_26_drive_0002_sync";
  const fs::path date = fuzz::ScratchDir() / sample_date.filename();
  fs::path drive = date / sample.filename();
  for (const char* stream : {"image_00", "image_01", "oxts", "velodyne_points"}) {
    fs::create_directories(drive / stream / "data");
  }
  for (const char* calib :
       {"calib_cam_to_cam.txt", "calib_velo_to_cam.txt", "calib_imu_to_velo.txt"}) {
    fs::copy_file(sample_date / calib, date / calib);
  }
  for (const char* times :
       {"image_00/timestamps.txt", "image_01/timestamps.txt", "oxts/timestamps.txt",
        "velodyne_points/timestamps.txt", "velodyne_points/timestamps_start.txt",
        "velodyne_points/timestamps_end.txt"}) {
    fs::copy_file(sample / times, drive / times);
  }
  const Eigen::MatrixXd size =
      KeyValueFile::Read(date / "calib_cam_to_cam.txt").Matrix("S_rect_00", 1, 2);
  const cv::Mat blank(static_cast<int>(size(0, 1)), static_cast<int>(size(0, 0)), CV_8U,
                      cv::Scalar(128));
  for (int i = 0; i < 2; ++i) {
    const std::string name = KittiFrameName(i, 10);
    for (const char* camera : {"image_00", "image_01"}) {
      cv::imwrite((drive / camera / "data" / (name + ".png")).string(), blank);
    }
    fuzz::WriteFile(drive / "velodyne_points" / "data" / (name + ".bin"), std::string(16, '\0'));
  }
  return drive;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path drive = MakeDrive();
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t end_of_line = input.find('\n');
  const std::string first = input.substr(0, end_of_line);
  const std::string rest = end_of_line == std::string::npos ? "" : input.substr(end_of_line + 1);
  fuzz::WriteFile(drive / "oxts" / "data" / (KittiFrameName(0, 10) + ".txt"), first);
  fuzz::WriteFile(drive / "oxts" / "data" / (KittiFrameName(1, 10) + ".txt"), rest);
  for (const OxtsPositions positions : {OxtsPositions::kGps, OxtsPositions::kVelocity}) {
    DriveLoadOptions options;
    options.oxts_positions = positions;
    fuzz::ParseOrReject([&] { fuzz::RequireFiniteDrive(LoadKittiRawDrive(drive, options)); });
  }
  return 0;
}
