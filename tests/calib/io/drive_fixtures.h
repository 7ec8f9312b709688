// Small drive folders for loader and bad-input tests: KITTI layouts made from the raw samples,
// and a synthetic native drive.
#pragma once

#include <filesystem>
#include <string>

namespace roadcalib::test {

// Copies the first `frames` frames of a raw sample drive ("0002") into a KITTI raw layout under
// the scratch folder `name`; returns the drive folder (DATE/DATE_drive_NNNN_sync).
std::filesystem::path MakeKittiRawCopy(const std::string& name, const std::string& drive,
                                       int frames);

// Builds a KITTI odometry layout ROOT/sequences/00 + ROOT/poses/00.txt from the first `frames`
// frames of raw drive `drive`: P0..P3 are its P_rect_0i, Tr is R_rect_00 [R|T]_velo_to_cam, the
// poses are cam0's. Returns ROOT/sequences/00.
std::filesystem::path MakeKittiOdometryFixture(const std::string& name, const std::string& drive,
                                               int frames);

// Writes a small synthetic native drive under the scratch folder `name`: camera 64x48 with a
// partner 0.5 m to the right, two LiDARs (one with per-point time, written as .bin; one as PCD),
// `frames` frames at 10 Hz, scans at 10 Hz for each LiDAR, 100 Hz poses along a straight road
// with a ground truth and an initial guess. Returns the drive folder.
std::filesystem::path MakeSyntheticNativeDrive(const std::string& name, int frames);

}  // namespace roadcalib::test
