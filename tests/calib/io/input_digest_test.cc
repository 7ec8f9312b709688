#include "calib/io/input_digest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "calib/io/input_error.h"
#include "calib/io/load_drive.h"
#include "calib/io/native_drive.h"
#include "tests/calib/io/drive_fixtures.h"
#include "tests/test_support.h"

namespace roadcalib {
namespace {

namespace fs = std::filesystem;

TEST(InputDigest, ACopyOfTheDriveHashesTheSameAndOneChangedByteDoesNot) {
  const fs::path folder = test::MakeSyntheticNativeDrive("digest_drive", 3);
  const Drive drive = LoadNativeDrive(folder, DriveLoadOptions{});
  const InputDigest digest = DigestDriveInputs(drive);
  ASSERT_EQ(digest.sha256.size(), 64u);
  // 3 frames of two images, 6 scans (two LiDARs), one trajectory file.
  EXPECT_EQ(digest.files, 3u * 2u + 6u + 1u);
  EXPECT_GT(digest.bytes, 0u);
  EXPECT_EQ(DigestDriveInputs(drive).sha256, digest.sha256);

  const fs::path copy = test::ScratchDir("digest_drive_copy") / "drive";
  fs::copy(folder, copy, fs::copy_options::recursive);
  const Drive copied = LoadNativeDrive(copy, DriveLoadOptions{});
  EXPECT_EQ(DigestDriveInputs(copied).sha256, digest.sha256) << "the hash depends on where the drive is";

  const fs::path scan = copied.scans[3].file;
  {
    std::fstream file(scan, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(17);
    file.put('\x5a');
  }
  const InputDigest changed = DigestDriveInputs(copied);
  EXPECT_NE(changed.sha256, digest.sha256);
  EXPECT_EQ(changed.files, digest.files);
  EXPECT_NE(Describe(changed).find("sha256 " + changed.sha256 + " over 13 files"), std::string::npos)
      << Describe(changed);
}

// KITTI's trajectory is a folder (oxts/data, one file per pose): each of its files is hashed.
TEST(InputDigest, AKittiDrivesOxtsFolderIsHashedFileByFile) {
  const fs::path folder = test::MakeKittiRawCopy("digest_kitti", "0002", 4);
  const Drive drive = LoadDrive(folder, DriveLoadOptions{});
  ASSERT_TRUE(fs::is_directory(drive.trajectory_file)) << drive.trajectory_file;
  std::size_t poses = 0;
  for (const auto& entry : fs::directory_iterator(drive.trajectory_file)) poses += entry.is_regular_file();
  ASSERT_GT(poses, 0u);
  const InputDigest digest = DigestDriveInputs(drive);
  ASSERT_EQ(digest.sha256.size(), 64u);
  std::size_t images = 0;
  for (const StereoFrame& frame : drive.frames) images += !frame.image.empty() + !frame.partner_image.empty();
  EXPECT_EQ(digest.files, images + drive.scans.size() + poses);

  const fs::path pose = drive.trajectory_file / "0000000002.txt";
  ASSERT_TRUE(fs::exists(pose));
  { std::ofstream(pose, std::ios::app) << " "; }
  EXPECT_NE(DigestDriveInputs(drive).sha256, digest.sha256) << "a changed pose went unnoticed";
}

TEST(InputDigest, AFileThatVanishedIsNamed) {
  const fs::path folder = test::MakeSyntheticNativeDrive("digest_vanished", 2);
  const Drive drive = LoadNativeDrive(folder, DriveLoadOptions{});
  fs::remove(drive.frames[1].partner_image);
  try {
    DigestDriveInputs(drive);
    FAIL() << "a missing image was hashed";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), drive.frames[1].partner_image);
  }
  EXPECT_EQ(Describe(InputDigest{}), "not recorded");
}

}  // namespace
}  // namespace roadcalib
