// Helpers shared by the test suites: the seeded random generator, paths to the sample data and
// to a scratch folder, and pose comparison.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <random>
#include <string>

namespace roadcalib::test {

void SeedRandom(unsigned seed);
std::mt19937& Random();

// ../shared/data beside the project (the KITTI raw samples); fails the test when missing.
std::filesystem::path SharedDataDir();
std::filesystem::path KittiRawDrive(const std::string& number);  // "0002" or "0009"
// A fresh empty folder under the build tree for this test, kept after the run for inspection.
std::filesystem::path ScratchDir(const std::string& name);

// Whether two poses agree within the given translation (m) and rotation (rad) tolerances.
testing::AssertionResult PosesNear(const Eigen::Isometry3d& expected,
                                   const Eigen::Isometry3d& actual, double translation_tol_m,
                                   double rotation_tol_rad);

}  // namespace roadcalib::test
