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

const TestDrive& StraightTestDrive() {
  static const TestDrive drive = [] {
    TestDrive d;
    d.options.scene_file = SceneFile("straight_crosswalk");
    d.options.out_folder = DriveFolder("sim_straight");
    d.options.seed = 7;
    d.options.duration_s = 2.5;
    d.options.image_scale = 0.5;
    d.options.start_m = 40.0;
    d.result = Simulate(d.options);
    d.drive = LoadNativeDrive(d.result.folder, DriveLoadOptions{});
    return d;
  }();
  return drive;
}

const TestDrive& CurvedTestDrive() {
  static const TestDrive drive = [] {
    TestDrive d;
    d.options.scene_file = SceneFile("curved_junction");
    d.options.out_folder = DriveFolder("sim_curved");
    d.options.seed = 9;
    d.options.duration_s = 2.0;
    d.options.image_scale = 0.25;
    d.options.start_m = 40.0;
    d.result = Simulate(d.options);
    d.drive = LoadNativeDrive(d.result.folder, DriveLoadOptions{});
    return d;
  }();
  return drive;
}

const TestDrive& CalibrationTestDrive() {
  static const TestDrive drive = [] {
    TestDrive d;
    d.options.scene_file = SceneFile("straight_crosswalk");
    d.options.out_folder = DriveFolder("sim_calibration");
    d.options.seed = 3;
    d.options.duration_s = 6.0;
    d.options.image_scale = 0.5;
    d.result = Simulate(d.options);
    d.drive = LoadNativeDrive(d.result.folder, DriveLoadOptions{});
    return d;
  }();
  return drive;
}

}  // namespace roadcalib::sim::test
