#include "tests/render/sim/sim_test_drive.h"

#include "calib/io/native_drive.h"
#include "tests/test_support.h"

namespace roadcalib::sim::test {

namespace {

// A scratch folder named after the test that first asks for the drive: ctest runs each test in
// a process of its own, in parallel, so the drives of two processes must not share a folder.
std::filesystem::path DriveFolder(const std::string& name) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string owner = test ? std::string(test->test_suite_name()) + "." + test->name() : "";
  return roadcalib::test::ScratchDir(name + "_" + owner) / "drive";
}

}  // namespace

std::filesystem::path SceneFile(const std::string& name) {
  return std::filesystem::path(ROADCALIB_SOURCE_DIR) / "assets" / "scenes" / (name + ".yaml");
}

namespace {

TestDrive MakeTestDrive(const std::string& folder, const std::string& scene, std::uint64_t seed,
                        double duration_s, double image_scale, double start_m) {
  TestDrive d;
  d.options.scene_file = SceneFile(scene);
  d.options.out_folder = DriveFolder(folder);
  d.options.seed = seed;
  d.options.duration_s = duration_s;
  d.options.image_scale = image_scale;
  d.options.start_m = start_m;
  d.result = Simulate(d.options);
  d.drive = LoadNativeDrive(d.result.folder, DriveLoadOptions{});
  return d;
}

}  // namespace

const TestDrive& StraightTestDrive() {
  static const TestDrive drive = MakeTestDrive("sim_straight", "straight_crosswalk", 7, 2.5, 0.5, 40.0);
  return drive;
}

const TestDrive& CurvedTestDrive() {
  static const TestDrive drive = MakeTestDrive("sim_curved", "curved_junction", 9, 2.0, 0.25, 40.0);
  return drive;
}

const TestDrive& CalibrationTestDrive() {
  static const TestDrive drive =
      MakeTestDrive("sim_calibration", "straight_crosswalk", 3, 6.0, 0.5, SimulationOptions{}.start_m);
  return drive;
}

}  // namespace roadcalib::sim::test
