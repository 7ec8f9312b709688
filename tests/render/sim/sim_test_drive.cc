#include "tests/render/sim/sim_test_drive.h"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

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

// The drives are simulated once per test program and build, not once per test: ctest runs each
// test in a process of its own, and a simulation takes seconds. The first process that needs a
// drive simulates it into a cache folder named after the program's executable (its time stamp
// and size, which change whenever the simulator does), and every test gets a copy of its own,
// so that tests which write into a drive's folder do not disturb each other.
struct Executable {
  std::string name;   // the test program's
  std::string stamp;  // its time stamp and size
};

Executable ThisExecutable() {
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe");
  const auto written = std::filesystem::last_write_time(exe).time_since_epoch().count();
  return {exe.filename().string(),
          std::to_string(written) + "_" + std::to_string(std::filesystem::file_size(exe))};
}

void WriteResult(const SimulationResult& r, const std::filesystem::path& file) {
  std::ofstream out(file);
  out.precision(17);
  out << r.scene_name << "\n"
      << r.frames << " " << r.scans << " " << r.points << " " << r.image_width << " "
      << r.image_height << " " << r.path_length_m << " " << r.seconds << "\n";
  for (const Eigen::Isometry3d* T : {&r.T_cam_vehicle, &r.initial_T_cam_vehicle}) {
    for (int i = 0; i < 16; ++i) out << T->matrix()(i / 4, i % 4) << " ";
    out << "\n";
  }
}

SimulationResult ReadResult(const std::filesystem::path& file) {
  std::ifstream in(file);
  SimulationResult r;
  std::getline(in, r.scene_name);
  in >> r.frames >> r.scans >> r.points >> r.image_width >> r.image_height >> r.path_length_m >>
      r.seconds;
  for (Eigen::Isometry3d* T : {&r.T_cam_vehicle, &r.initial_T_cam_vehicle}) {
    for (int i = 0; i < 16; ++i) in >> T->matrix()(i / 4, i % 4);
  }
  if (!in) throw std::runtime_error("unreadable cached simulation result " + file.string());
  return r;
}

// The cached simulation of these options (made when missing), as a folder holding drive/.
std::filesystem::path CachedSimulation(const std::string& name, SimulationOptions options) {
  const std::filesystem::path root =
      std::filesystem::path(ROADCALIB_TEST_OUTPUT_DIR) / "drive_cache";
  const Executable exe = ThisExecutable();
  const std::string prefix = name + "_" + exe.name + "_";
  const std::filesystem::path cache = root / (prefix + exe.stamp);
  if (std::filesystem::exists(cache / "complete")) return cache;
  std::filesystem::create_directories(root);
  // This program's copies from its earlier builds go (46 MB each).
  for (const auto& entry : std::filesystem::directory_iterator(root)) {
    const std::string other = entry.path().filename().string();
    if (other.rfind(prefix, 0) == 0 && other.find(".partial") == std::string::npos &&
        entry.path() != cache) {
      std::error_code ignored;  // a process of the old build may still be reading it
      std::filesystem::remove_all(entry.path(), ignored);
    }
  }
  const std::filesystem::path partial =
      cache.string() + ".partial" + std::to_string(static_cast<long>(::getpid()));
  std::filesystem::remove_all(partial);
  options.out_folder = partial / "drive";
  WriteResult(Simulate(options), partial / "result.txt");
  std::ofstream(partial / "complete") << "done\n";
  std::error_code taken;  // another process may have finished first: its copy is as good
  std::filesystem::rename(partial, cache, taken);
  if (taken) std::filesystem::remove_all(partial);
  return cache;
}

enum class Sensors { kRealistic, kIdeal };

TestDrive MakeTestDrive(const std::string& folder, const std::string& scene, std::uint64_t seed,
                        double duration_s, double image_scale, double start_m,
                        Sensors sensors = Sensors::kRealistic) {
  TestDrive d;
  if (sensors == Sensors::kIdeal) MakeIdeal(&d.options);
  d.options.scene_file = SceneFile(scene);
  d.options.seed = seed;
  d.options.duration_s = duration_s;
  d.options.image_scale = image_scale;
  d.options.start_m = start_m;
  const std::filesystem::path cache = CachedSimulation(folder, d.options);
  d.options.out_folder = DriveFolder(folder);
  std::filesystem::remove_all(d.options.out_folder);
  std::filesystem::copy(cache / "drive", d.options.out_folder,
                        std::filesystem::copy_options::recursive);
  d.result = ReadResult(cache / "result.txt");
  d.result.folder = d.options.out_folder;
  d.drive = LoadNativeDrive(d.result.folder, DriveLoadOptions{});
  return d;
}

}  // namespace

const TestDrive& StraightTestDrive() {
  static const TestDrive drive =
      MakeTestDrive("sim_straight", "straight_crosswalk", 7, 2.5, 0.5, 40.0, Sensors::kIdeal);
  return drive;
}

const TestDrive& CurvedTestDrive() {
  static const TestDrive drive = MakeTestDrive("sim_curved", "curved_junction", 9, 2.0, 0.25, 40.0);
  return drive;
}

const TestDrive& CalibrationTestDrive() {
  static const TestDrive drive = MakeTestDrive("sim_calibration", "straight_crosswalk", 3, 6.0, 0.5,
                                               SimulationOptions{}.start_m, Sensors::kIdeal);
  return drive;
}

const TestDrive& RealisticTestDrive() {
  static const TestDrive drive = MakeTestDrive("sim_realistic", "straight_crosswalk", 3, 6.0, 0.5,
                                               SimulationOptions{}.start_m, Sensors::kRealistic);
  return drive;
}

}  // namespace roadcalib::sim::test
