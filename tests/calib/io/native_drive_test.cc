#include "calib/io/native_drive.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "calib/io/input_error.h"
#include "calib/io/kitti_raw.h"
#include "calib/io/load_drive.h"
#include "render/geometry/rigid_transform.h"
#include "tests/calib/io/drive_fixtures.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

void ExpectSameDrive(const Drive& expected, const Drive& actual) {
  EXPECT_EQ(expected.name, actual.name);
  EXPECT_EQ(expected.camera_name, actual.camera_name);
  EXPECT_EQ(expected.partner_name, actual.partner_name);
  EXPECT_TRUE(expected.stereo.camera.K().isApprox(actual.stereo.camera.K(), 1e-15));
  EXPECT_EQ(expected.stereo.partner_x_m, actual.stereo.partner_x_m);
  ASSERT_EQ(expected.lidars.size(), actual.lidars.size());
  for (std::size_t i = 0; i < expected.lidars.size(); ++i) {
    EXPECT_EQ(expected.lidars[i].name, actual.lidars[i].name);
    EXPECT_TRUE(test::PosesNear(expected.lidars[i].T_vehicle_lidar, actual.lidars[i].T_vehicle_lidar,
                                1e-12, 1e-12));
  }
  EXPECT_TRUE(test::PosesNear(expected.initial_T_cam_vehicle, actual.initial_T_cam_vehicle, 1e-12,
                              1e-12));
  ASSERT_EQ(expected.ground_truth_T_cam_vehicle.has_value(),
            actual.ground_truth_T_cam_vehicle.has_value());
  if (expected.ground_truth_T_cam_vehicle) {
    EXPECT_TRUE(test::PosesNear(*expected.ground_truth_T_cam_vehicle,
                                *actual.ground_truth_T_cam_vehicle, 1e-12, 1e-12));
  }
  ASSERT_EQ(expected.frames.size(), actual.frames.size());
  for (std::size_t i = 0; i < expected.frames.size(); ++i) {
    EXPECT_EQ(expected.frames[i].frame_index, actual.frames[i].frame_index);
    EXPECT_NEAR(expected.frames[i].timestamp_s, actual.frames[i].timestamp_s, 1e-6);
    EXPECT_EQ(cv::norm(expected.LoadImage(expected.frames[i]), actual.LoadImage(actual.frames[i]),
                       cv::NORM_INF),
              0.0);
    EXPECT_EQ(cv::norm(expected.LoadImage(expected.frames[i], true),
                       actual.LoadImage(actual.frames[i], true), cv::NORM_INF),
              0.0);
  }
  ASSERT_EQ(expected.scans.size(), actual.scans.size());
  for (std::size_t i = 0; i < expected.scans.size(); ++i) {
    EXPECT_EQ(expected.scans[i].lidar_index, actual.scans[i].lidar_index);
    EXPECT_NEAR(expected.scans[i].timestamp_s, actual.scans[i].timestamp_s, 1e-6);
    const LidarScan a = expected.LoadScan(expected.scans[i]);
    const LidarScan b = actual.LoadScan(actual.scans[i]);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.points_lidar, b.points_lidar);
    EXPECT_EQ(a.intensity, b.intensity);
    EXPECT_EQ(a.time_offset_s, b.time_offset_s);
  }
  ASSERT_EQ(expected.trajectory.size(), actual.trajectory.size());
  for (std::size_t i = 0; i < expected.trajectory.size(); ++i) {
    EXPECT_NEAR(expected.trajectory.times_s()[i], actual.trajectory.times_s()[i], 1e-6);
    EXPECT_TRUE(test::PosesNear(expected.trajectory.poses()[i], actual.trajectory.poses()[i], 1e-9,
                                1e-9));
  }
}

TEST(NativeDrive, KittiDriveRoundTripsThroughTheNativeFormat) {
  DriveLoadOptions options;
  options.frames = FrameRange::Parse("0:3");
  const Drive kitti = LoadKittiRawDrive(test::KittiRawDrive("0002"), options);
  const auto folder = test::ScratchDir("native_round_trip_kitti") / "drive";
  WriteNativeDrive(kitti, folder);
  const Drive native = LoadDrive(folder, DriveLoadOptions{});
  EXPECT_EQ(native.format, DriveFormat::kNative);
  ExpectSameDrive(kitti, native);
  // Written again from the native copy, the files are byte-identical: the format is stable.
  const auto again = test::ScratchDir("native_round_trip_again") / "drive";
  WriteNativeDrive(native, again);
  ExpectSameDrive(native, LoadNativeDrive(again, DriveLoadOptions{}));
  std::ifstream a(folder / kNativeManifestName), b(again / kNativeManifestName);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}),
            std::string(std::istreambuf_iterator<char>(b), {}));
}

TEST(NativeDrive, SyntheticDriveKeepsPointTimeAndPcdScans) {
  const auto folder = test::MakeSyntheticNativeDrive("native_synthetic", 3);
  const Drive drive = LoadNativeDrive(folder, DriveLoadOptions{});
  ASSERT_EQ(drive.lidars.size(), 2u);
  ASSERT_EQ(drive.scans.size(), 6u);
  EXPECT_EQ(drive.scans[0].format, ScanFileFormat::kBinXyzit);
  EXPECT_EQ(drive.scans[1].format, ScanFileFormat::kPcd);
  const LidarScan timed = drive.LoadScan(drive.scans[0]);
  ASSERT_TRUE(timed.HasPointTime());
  EXPECT_FLOAT_EQ(timed.time_offset_s[100], 1e-2F);
  EXPECT_FALSE(drive.LoadScan(drive.scans[1]).HasPointTime());
  EXPECT_EQ(drive.trajectory.size(), 41u);
  EXPECT_EQ(drive.initial_guess_source, "test: truth moved by 0.2 m and 0.03 rad");
  ExpectSameDrive(drive, LoadNativeDrive(WriteNativeDrive(drive, folder.parent_path() / "copy"),
                                         DriveLoadOptions{}));
}

TEST(NativeDrive, PartnerCameraCanBeTheCalibratedOne) {
  const auto folder = test::MakeSyntheticNativeDrive("native_partner", 2);
  const Drive left = LoadNativeDrive(folder, DriveLoadOptions{});
  DriveLoadOptions options;
  options.camera = 1;
  const Drive right = LoadNativeDrive(folder, options);
  EXPECT_EQ(right.camera_name, "cam_right");
  EXPECT_EQ(right.partner_name, "cam_left");
  EXPECT_DOUBLE_EQ(right.stereo.partner_x_m, -0.5);
  EXPECT_EQ(right.frames[0].image, left.frames[0].partner_image);
  const Eigen::Isometry3d T_right_left =
      *right.ground_truth_T_cam_vehicle * left.ground_truth_T_cam_vehicle->inverse();
  EXPECT_TRUE(T_right_left.translation().isApprox(Eigen::Vector3d(-0.5, 0, 0), 1e-12));
  options.camera = 2;
  EXPECT_THROW(LoadNativeDrive(folder, options), InputError);
}

TEST(NativeDrive, ManifestAcceptsXyzRpyTransforms) {
  const auto folder = test::MakeSyntheticNativeDrive("native_xyz_rpy", 2);
  const Drive before = LoadNativeDrive(folder, DriveLoadOptions{});
  std::ifstream in(folder / kNativeManifestName);
  std::string manifest(std::istreambuf_iterator<char>(in), {});
  // Replace the ground-truth matrix by a hand-written xyz/rpy form.
  const auto truth = manifest.find("ground_truth:");
  const auto matrix_start = manifest.find("matrix:", truth);
  const auto matrix_end = manifest.find('\n', matrix_start);
  manifest.replace(matrix_start, matrix_end - matrix_start,
                   "{xyz_m: [1, 2, 3], rpy_deg: [10, -20, 30]}");
  std::ofstream(folder / kNativeManifestName) << manifest;
  const Drive after = LoadNativeDrive(folder, DriveLoadOptions{});
  Vector6d v;
  v << 1, 2, 3, 10 * M_PI / 180, -20 * M_PI / 180, 30 * M_PI / 180;
  ASSERT_TRUE(after.ground_truth_T_cam_vehicle);
  EXPECT_TRUE(test::PosesNear(FromXyzRpy(v), *after.ground_truth_T_cam_vehicle, 1e-12, 1e-12));
  EXPECT_TRUE(test::PosesNear(before.initial_T_cam_vehicle, after.initial_T_cam_vehicle, 1e-12, 1e-12));
}

TEST(NativeDriveWriter, TruthImagesLandBesideTheDrive) {
  const Drive description = LoadNativeDrive(test::MakeSyntheticNativeDrive("native_truth_desc", 1),
                                            DriveLoadOptions{});
  const auto dir = test::ScratchDir("native_truth");
  NativeDriveWriter writer(dir / "drive", description);
  writer.AddFrame(4, 1000.0, cv::Mat(48, 64, CV_8U, cv::Scalar(1)), cv::Mat(48, 64, CV_8U));
  writer.AddTruthImage("road_mask", 4, cv::Mat(48, 64, CV_8U, cv::Scalar(255)));
  writer.SetTrajectory(description.trajectory);
  LidarScan scan;
  scan.points_lidar.emplace_back(1.0F, 2.0F, 3.0F);
  scan.intensity.push_back(0.5F);
  writer.AddScan(0, 1000.0, scan);
  writer.Finish();
  const Drive drive = LoadNativeDrive(dir / "drive", DriveLoadOptions{});
  const cv::Mat mask = cv::imread(TruthImagePath(drive, "road_mask", 4).string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(mask.empty());
  EXPECT_EQ(cv::countNonZero(mask), 48 * 64);
}

TEST(NativeDriveWriter, AnUnfinishedWriteLeavesNothingBehind) {
  const auto dir = test::ScratchDir("native_unfinished");
  const Drive description = LoadNativeDrive(test::MakeSyntheticNativeDrive("native_desc", 1),
                                            DriveLoadOptions{});
  {
    NativeDriveWriter writer(dir / "drive", description);
    writer.AddFrame(0, 1000.0, cv::Mat(48, 64, CV_8U, cv::Scalar(7)),
                    cv::Mat(48, 64, CV_8U, cv::Scalar(9)));
    // Staged inside the folder under a per-run name; no manifest yet, so no drive.
    std::size_t staging = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir / "drive")) {
      staging += entry.path().filename().string().rfind(kStagingPrefix, 0) == 0;
    }
    EXPECT_EQ(staging, 1u);
    EXPECT_FALSE(IsNativeDrive(dir / "drive"));
    EXPECT_THROW(writer.AddFrame(1, 1000.1, cv::Mat(10, 10, CV_8U), cv::Mat(10, 10, CV_8U)),
                 std::invalid_argument);
  }  // destroyed without Finish(), as when a run fails
  EXPECT_FALSE(std::filesystem::exists(dir / "drive"));
  // An existing drive is not overwritten unless asked.
  const auto existing = test::MakeSyntheticNativeDrive("native_existing", 1);
  EXPECT_THROW(NativeDriveWriter(existing, description), InputError);
}

// Asked to, the writer replaces a drive it wrote: the old drive's files that the new one does not
// have are removed, a file the user put beside them is not.
TEST(NativeDriveWriter, OverwritingReplacesOnlyTheDrivesOwnFiles) {
  const auto folder = test::MakeSyntheticNativeDrive("native_overwrite", 3);
  std::ofstream(folder / "my_notes.txt") << "mine";
  const Drive longer = LoadNativeDrive(folder, DriveLoadOptions{});
  ASSERT_EQ(longer.frames.size(), 3u);
  Drive shorter = longer;
  shorter.frames.resize(1);
  shorter.scans.resize(2);
  std::vector<cv::Mat> images, partners;
  for (const StereoFrame& frame : shorter.frames) {
    images.push_back(shorter.LoadImage(frame));
    partners.push_back(shorter.LoadImage(frame, true));
  }
  std::vector<LidarScan> scans;
  for (const ScanRecord& scan : shorter.scans) scans.push_back(shorter.LoadScan(scan));
  {
    NativeDriveWriter writer(folder, shorter, /*overwrite=*/true);
    for (std::size_t i = 0; i < shorter.frames.size(); ++i) {
      writer.AddFrame(shorter.frames[i].frame_index, shorter.frames[i].timestamp_s, images[i], partners[i]);
    }
    for (std::size_t i = 0; i < shorter.scans.size(); ++i) {
      writer.AddScan(shorter.scans[i].lidar_index, shorter.scans[i].timestamp_s, scans[i],
                     shorter.scans[i].format == ScanFileFormat::kPcd);
    }
    writer.SetTrajectory(shorter.trajectory);
    writer.Finish();
  }
  const Drive reread = LoadNativeDrive(folder, DriveLoadOptions{});
  EXPECT_EQ(reread.frames.size(), 1u);
  EXPECT_EQ(reread.scans.size(), 2u);
  for (const StereoFrame& frame : longer.frames) {
    EXPECT_EQ(std::filesystem::exists(frame.image), frame.frame_index == shorter.frames[0].frame_index)
        << frame.image;
  }
  std::ifstream notes(folder / "my_notes.txt");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(notes), {}), "mine");
}

}  // namespace
}  // namespace roadcalib
