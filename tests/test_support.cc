#include "tests/test_support.h"

#include <sstream>

#include "render/geometry/rigid_transform.h"

namespace roadcalib::test {
namespace {
std::mt19937 random_generator;
}

void SeedRandom(unsigned seed) { random_generator.seed(seed); }
std::mt19937& Random() { return random_generator; }

std::filesystem::path SharedDataDir() {
  const std::filesystem::path dir = ROADCALIB_SHARED_DATA_DIR;
  EXPECT_TRUE(std::filesystem::is_directory(dir))
      << dir << " is missing: the tests need ../shared/data beside the project";
  return dir;
}

std::filesystem::path KittiRawDrive(const std::string& number) {
  return SharedDataDir() / "kitti_raw" / "2011_09_26" / ("2011_09_26_drive_" + number + "_sync");
}

std::filesystem::path ScratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(ROADCALIB_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

testing::AssertionResult PosesNear(const Eigen::Isometry3d& expected,
                                   const Eigen::Isometry3d& actual, double translation_tol_m,
                                   double rotation_tol_rad) {
  const double dt = (expected.translation() - actual.translation()).norm();
  const double dr = RotationAngle(expected.inverse() * actual);
  if (dt <= translation_tol_m && dr <= rotation_tol_rad) return testing::AssertionSuccess();
  std::ostringstream message;
  message << "poses differ by " << dt << " m and " << dr << " rad (tolerances "
          << translation_tol_m << " m, " << rotation_tol_rad << " rad)\nexpected\n"
          << expected.matrix() << "\nactual\n"
          << actual.matrix();
  return testing::AssertionFailure() << message.str();
}

}  // namespace roadcalib::test
