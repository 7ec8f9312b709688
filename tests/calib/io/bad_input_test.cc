// Bad input of every kind a loader meets gets an InputError whose message names the file and
// says what is wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>

#include "calib/io/extrinsic_file.h"
#include "calib/io/input_error.h"
#include "calib/io/load_drive.h"
#include "calib/io/native_drive.h"
#include "calib/io/plausibility.h"
#include "calib/io/scan_file.h"
#include "tests/calib/io/drive_fixtures.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteText(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

// Replaces the first occurrence of `from` in `file` by `to`; the test fails if it is absent.
void EditFile(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = ReadText(file);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " not in " << file;
  text.replace(at, from.size(), to);
  WriteText(file, text);
}

// Runs `load` and checks that it throws an InputError whose message holds every fragment.
template <typename Load>
void ExpectInputError(Load load, const std::vector<std::string>& fragments) {
  try {
    load();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    const std::string message = error.what();
    for (const std::string& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "message '" << message << "' lacks '" << fragment << "'";
    }
  }
}

Drive Load(const fs::path& folder) { return LoadDrive(folder, DriveLoadOptions{}); }

TEST(BadInput, MissingFolder) {
  ExpectInputError([] { Load("/no/such/drive"); }, {"/no/such/drive", "does not exist"});
}

TEST(BadInput, FolderThatIsNoDrive) {
  const auto dir = test::ScratchDir("bad_not_a_drive");
  ExpectInputError([&] { Load(dir); }, {dir.string(), "not a drive"});
}

TEST(BadInput, TruncatedKittiScan) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_truncated_scan", "0002", 2);
  const fs::path scan = drive_dir / "velodyne_points/data/0000000001.bin";
  fs::resize_file(scan, fs::file_size(scan) - 6);
  const Drive drive = Load(drive_dir);  // scans are read lazily
  ExpectInputError([&] { drive.LoadScan(drive.scans[1]); },
                   {"0000000001.bin", "truncated", "16-byte"});
}

TEST(BadInput, CalibrationWithAMissingKey) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_missing_key", "0002", 2);
  EditFile(drive_dir.parent_path() / "calib_cam_to_cam.txt", "P_rect_00:", "P_wrong_00:");
  ExpectInputError([&] { Load(drive_dir); }, {"calib_cam_to_cam.txt", "missing key 'P_rect_00'"});
}

TEST(BadInput, CalibrationWithTooFewNumbers) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_short_key", "0002", 2);
  EditFile(drive_dir.parent_path() / "calib_velo_to_cam.txt", "T: -4.069766e-03", "T:");
  ExpectInputError([&] { Load(drive_dir); }, {"calib_velo_to_cam.txt", "'T'", "expected 3"});
}

TEST(BadInput, CalibrationRotationThatIsNoRotation) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_rotation", "0002", 2);
  EditFile(drive_dir.parent_path() / "calib_imu_to_velo.txt", "R: 9.999976e-01", "R: 1.9999976e+00");
  ExpectInputError([&] { Load(drive_dir); }, {"calib_imu_to_velo.txt", "not a rotation"});
}

TEST(BadInput, ImageOfTheWrongSize) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_image_size", "0002", 2);
  cv::imwrite((drive_dir / "image_00/data/0000000000.png").string(),
              cv::Mat(480, 640, CV_8U, cv::Scalar(128)));
  ExpectInputError([&] { Load(drive_dir); }, {"0000000000.png", "640x480", "1242x375"});
}

TEST(BadInput, TimestampsOutOfOrder) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_timestamps", "0002", 2);
  const fs::path file = drive_dir / "image_00/timestamps.txt";
  std::istringstream lines(ReadText(file));
  std::string first, second, rest;
  std::getline(lines, first);
  std::getline(lines, second);
  rest.assign(std::istreambuf_iterator<char>(lines), {});
  WriteText(file, second + "\n" + first + "\n" + rest);
  ExpectInputError([&] { Load(drive_dir); }, {"image_00/timestamps.txt", "out of order"});
}

TEST(BadInput, PosesThatDoNotCoverAScan) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_pose_cover", "0002", 3);
  fs::remove(drive_dir / "oxts/data/0000000000.txt");
  ExpectInputError([&] { Load(drive_dir); }, {"oxts", "do not cover", "0000000000"});
}

TEST(BadInput, NoOxtsSamplesAtAllIsAnErrorNotACrash) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_no_oxts", "0002", 3);
  for (const auto& entry : fs::directory_iterator(drive_dir / "oxts/data")) fs::remove(entry.path());
  EXPECT_THROW(Load(drive_dir), InputError);
}

TEST(BadInput, AnOxtsSampleWithoutItsVelocityIsNamed) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_oxts_velocity", "0002", 3);
  WriteText(drive_dir / "oxts/data/0000000001.txt", "49.0 8.4 114.0 0.0 0.0 1.8 1.0 2.0\n");
  ExpectInputError([&] { Load(drive_dir); }, {"0000000001.txt", "vf vl vu"});
}

TEST(BadInput, NativePosesThatDoNotCoverAScan) {
  const auto folder = test::MakeSyntheticNativeDrive("bad_native_cover", 3);
  // Keep the header and the first 20 poses (0.2 s): the last frame and its scans fall outside.
  std::istringstream lines(ReadText(folder / "poses.txt"));
  std::string kept, line;
  for (int i = 0; i < 21 && std::getline(lines, line); ++i) kept += line + "\n";
  WriteText(folder / "poses.txt", kept);
  ExpectInputError([&] { Load(folder); }, {"poses.txt", "do not cover"});
}

TEST(BadInput, NativePosesOutOfOrder) {
  const auto folder = test::MakeSyntheticNativeDrive("bad_native_pose_order", 2);
  EditFile(folder / "poses.txt", "999.96", "999.99");  // the second pose now follows the third
  ExpectInputError([&] { Load(folder); }, {"poses.txt", "out of order"});
}

TEST(BadInput, NativeManifestFieldMissingOrMistyped) {
  const auto folder = test::MakeSyntheticNativeDrive("bad_native_manifest", 2);
  const fs::path manifest = folder / kNativeManifestName;
  const std::string original = ReadText(manifest);
  EditFile(manifest, "fx:", "focal:");
  ExpectInputError([&] { Load(folder); }, {"drive.yaml", "missing field 'camera.fx'"});
  WriteText(manifest, original);
  EditFile(manifest, "width: 64", "width: wide");
  ExpectInputError([&] { Load(folder); }, {"drive.yaml", "field 'camera.width'", "number"});
  WriteText(manifest, original);
  // A fractional size is not cut down to a whole one without a word.
  EditFile(manifest, "width: 64", "width: 64.5");
  ExpectInputError([&] { Load(folder); },
                   {"drive.yaml", "field 'camera.width': expected a whole number, 1 or more"});
  WriteText(manifest, original);
  EditFile(manifest, "roadcalib_drive: 1", "roadcalib_drive: 7");
  ExpectInputError([&] { Load(folder); }, {"drive.yaml", "version 7"});
  WriteText(manifest, original);
  EditFile(manifest, "name: cam_left", "name: [cam_left");
  ExpectInputError([&] { Load(folder); }, {"drive.yaml", "not valid YAML"});
}

TEST(BadInput, NativeListedFileMissing) {
  const auto folder = test::MakeSyntheticNativeDrive("bad_native_missing_scan", 2);
  fs::remove(folder / "scans/lidar_left/000002.bin");
  ExpectInputError([&] { Load(folder); }, {"000002.bin", "scans.txt", "missing"});
}

TEST(BadInput, NativeImageOfTheWrongSize) {
  const auto folder = test::MakeSyntheticNativeDrive("bad_native_image", 2);
  cv::imwrite((folder / "images/cam_left/000000.png").string(), cv::Mat(10, 10, CV_8U));
  ExpectInputError([&] { Load(folder); }, {"000000.png", "10x10", "64x48"});
}

TEST(BadInput, FrameRangeWithNoFrame) {
  DriveLoadOptions options;
  options.frames = FrameRange::Parse("100:200");
  ExpectInputError([&] { LoadDrive(test::KittiRawDrive("0002"), options); },
                   {"no frame", "100:200"});
  EXPECT_THROW(FrameRange::Parse("5:2"), std::invalid_argument);
  EXPECT_THROW(FrameRange::Parse("x:2"), std::invalid_argument);
  EXPECT_THROW(FrameRange::Parse("7"), std::invalid_argument);
}

TEST(BadInput, KittiCameraThatDoesNotExist) {
  DriveLoadOptions options;
  options.camera = 5;
  ExpectInputError([&] { LoadDrive(test::KittiRawDrive("0002"), options); },
                   {"camera 5", "0 to 3"});
}

// Plausibility, not only finiteness: values no real rig or drive has are errors naming the file.

TEST(BadInput, KittiCalibrationThatPutsTheLidarFarFromTheCar) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_far_lidar", "0002", 2);
  EditFile(drive_dir.parent_path() / "calib_velo_to_cam.txt", "T: -4.069766e-03", "T: 1e30");
  ExpectInputError([&] { Load(drive_dir); },
                   {"calib_velo_to_cam.txt", "1e+30 m is not a sensor on a vehicle"});
}

TEST(BadInput, KittiCalibrationKeyGivenTwice) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_repeated_key", "0002", 2);
  const fs::path file = drive_dir.parent_path() / "calib_cam_to_cam.txt";
  WriteText(file, ReadText(file) + "P_rect_00: 500 0 600 0 0 500 170 0 0 0 1 0\n");
  ExpectInputError([&] { Load(drive_dir); },
                   {"calib_cam_to_cam.txt", "key 'P_rect_00' appears twice"});
}

TEST(BadInput, OxtsLatitudeBeyondThePole) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_latitude", "0002", 3);
  EditFile(drive_dir / "oxts/data/0000000001.txt", "49.0", "91.0");
  ExpectInputError([&] { Load(drive_dir); }, {"0000000001.txt", "latitude 91", "-90 < lat < 90"});
}

TEST(BadInput, AGpsJumpBetweenTwoFramesIsNamed) {
  const auto drive_dir = test::MakeKittiRawCopy("bad_gps_jump", "0002", 3);
  EditFile(drive_dir / "oxts/data/0000000001.txt", "49.0", "49.01");  // about 1 km north
  DriveLoadOptions options;
  options.oxts_positions = OxtsPositions::kGps;
  ExpectInputError([&] { LoadDrive(drive_dir, options); },
                   {"oxts", "pose 1", "faster than any vehicle", "a jump in the positions"});
}

// A drive at 10 m/s, sampled at `rate_hz` for `seconds`, with the positions after `jump_at`
// moved forward by `jump_m` and every position off by up to `noise_m`.
Trajectory DriveWithAJump(double rate_hz, double seconds, std::size_t jump_at, double jump_m,
                          double noise_m = 0.0) {
  std::vector<double> times;
  std::vector<Eigen::Isometry3d> poses;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(-noise_m, noise_m);
  for (std::size_t i = 0; i < static_cast<std::size_t>(rate_hz * seconds); ++i) {
    times.push_back(static_cast<double>(i) / rate_hz);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(10.0 * times.back() + (i >= jump_at ? jump_m : 0.0),
                                         noise(random), noise(random));
    poses.push_back(pose);
  }
  return Trajectory(times, poses);
}

TEST(BadInput, AJumpTooSmallForTheSpeedBoundIsAnAccelerationNoVehicleHas) {
  // 5 m in one 0.1 s step is 60 m/s, a speed some vehicles reach; as an acceleration it is not.
  ExpectInputError([] { CheckTrajectoryPlausible(DriveWithAJump(10, 3, 15, 5.0), "oxts"); },
                   {"oxts", "the poses after pose", "m/s^2", "harder than any vehicle",
                    "a jump in the positions"});
  // A 100 Hz INS with a centimetre of noise, and a drive too short for two windows, pass.
  EXPECT_NO_THROW(CheckTrajectoryPlausible(DriveWithAJump(100, 5, 0, 0.0, 0.01), "ins"));
  EXPECT_NO_THROW(CheckTrajectoryPlausible(DriveWithAJump(10, 0.9, 4, 3.0), "short"));
  // An emergency stop from 20 m/s at 9 m/s^2 passes.
  std::vector<double> times;
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.1 * i;
    const double moving = std::min(t, 20.0 / 9.0);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation().x() = 20.0 * moving - 0.5 * 9.0 * moving * moving;
    times.push_back(t);
    poses.push_back(pose);
  }
  EXPECT_NO_THROW(CheckTrajectoryPlausible(Trajectory(times, poses), "braking"));
}

TEST(BadInput, NativeInitialGuessFarFromTheCar) {
  const auto folder = test::MakeSyntheticNativeDrive("bad_native_far_guess", 2);
  const fs::path manifest = folder / kNativeManifestName;
  const std::string text = ReadText(manifest);
  const auto guess = text.find("matrix: [", text.find("initial_guess:"));
  ASSERT_NE(guess, std::string::npos);
  std::string edited = text;
  // The 4th number of the row-major matrix is the translation's x.
  std::size_t at = guess + 9;
  for (int comma = 0; comma < 3; ++comma) at = edited.find(',', at) + 1;
  edited.replace(at, edited.find(',', at) - at, " 1e30");
  WriteText(manifest, edited);
  ExpectInputError([&] { Load(folder); },
                   {"drive.yaml", "field 'initial_guess.T_cam_vehicle'", "not a sensor on a vehicle"});
}

TEST(BadInput, NativePathsOutsideTheDriveAreRefused) {
  const auto folder = test::MakeSyntheticNativeDrive("bad_native_outside", 2);
  const std::string scans = ReadText(folder / "scans.txt");
  EditFile(folder / "scans.txt", "scans/lidar_left/000000.bin", "../../../../etc/passwd");
  ExpectInputError([&] { Load(folder); }, {"scans.txt", "'../../../../etc/passwd'", "outside the drive"});
  WriteText(folder / "scans.txt", scans);
  EditFile(folder / "scans.txt", "scans/lidar_left/000000.bin", "/etc/passwd");
  ExpectInputError([&] { Load(folder); }, {"scans.txt", "'/etc/passwd'", "outside the drive"});
  WriteText(folder / "scans.txt", scans);
  EditFile(folder / kNativeManifestName, "poses: poses.txt", "poses: /etc/passwd");
  ExpectInputError([&] { Load(folder); }, {"drive.yaml", "field 'poses'", "outside the drive"});
}

TEST(BadInput, NativeManifestFieldGivenTwice) {
  const auto folder = test::MakeSyntheticNativeDrive("bad_native_repeated", 2);
  const fs::path manifest = folder / kNativeManifestName;
  WriteText(manifest, ReadText(manifest) + "name: another\n");
  ExpectInputError([&] { Load(folder); }, {"drive.yaml", "field 'name' is given twice"});
}

TEST(BadInput, AnExtrinsicFileFarFromTheCar) {
  const auto dir = test::ScratchDir("bad_extrinsic_far");
  WriteText(dir / "extrinsic.yaml", "T_cam_vehicle:\n  xyz_m: [1e20, 0, 0]\n  rpy_deg: [0, 0, 0]\n");
  ExpectInputError([&] { ReadExtrinsicFile(dir / "extrinsic.yaml"); },
                   {"extrinsic.yaml", "1e+20 m is not a sensor on a vehicle"});
}

// Found by fuzzing (tests/fuzz): headers PCL's reader trusts, and a YAML file of aliases of
// aliases that holds billions of values in a few hundred bytes.
TEST(BadInput, PcdHeadersThatDoNotFitTheirFile) {
  const auto dir = test::ScratchDir("bad_pcd_headers");
  const std::string head = "VERSION .7\nFIELDS x y z intensity\n";
  const auto expect = [&](const std::string& name, const std::string& header, const std::string& what) {
    WriteText(dir / name, head + header + "DATA binary\n" + std::string(64, 'x'));
    ExpectInputError([&] { ReadScanFile(dir / name, ScanFileFormat::kPcd); }, {name, what});
  };
  expect("size_zero.pcd", "SIZE 4 4 0 0\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n",
         "PCD");
  expect("huge.pcd", "SIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 4000000000\nHEIGHT 1\nPOINTS 4000000000\n",
         "PCD");
  expect("short.pcd", "SIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 100\nHEIGHT 1\nPOINTS 100\n",
         "truncated");
}

TEST(BadInput, AYamlFileOfAliasesOfAliases) {
  const auto dir = test::ScratchDir("bad_yaml_aliases");
  std::string yaml = "l0: &l0 [x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 9; ++level) {
    const std::string below = "*l" + std::to_string(level - 1);
    yaml += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int k = 0; k < 9; ++k) yaml += (k ? ", " : "") + below;
    yaml += "]\n";
  }
  WriteText(dir / "extrinsic.yaml", yaml);
  ExpectInputError([&] { ReadExtrinsicFile(dir / "extrinsic.yaml"); },
                   {"extrinsic.yaml", "more than 100000 values"});
  WriteText(dir / "self.yaml", "a: &a [*a]\n");  // an alias of its own parent nests without end
  ExpectInputError([&] { ReadExtrinsicFile(dir / "self.yaml"); }, {"self.yaml", "nests deeper than"});
}

TEST(BadInput, AnAzimuthRangeThatIsNotANumber) {
  EXPECT_THROW(AzimuthRange::Parse("nan:10"), std::invalid_argument);
  EXPECT_THROW(AzimuthRange::Parse("10:inf"), std::invalid_argument);
}

}  // namespace
}  // namespace roadcalib
