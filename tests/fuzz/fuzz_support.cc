#include "tests/fuzz/fuzz_support.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace roadcalib::fuzz {
namespace fs = std::filesystem;
namespace {

struct OwnFolder {
  fs::path path;
  OwnFolder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string name =
        (tmp && *tmp ? std::string(tmp) : std::string("/tmp")) + "/roadcalib-fuzz-XXXXXX";
    if (!mkdtemp(name.data())) throw std::runtime_error("mkdtemp failed for " + name);
    path = name;
  }
  ~OwnFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

}  // namespace

const fs::path& ScratchDir() {
  static const OwnFolder folder;
  return folder.path;
}

void WriteFile(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

fs::path WriteInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  fs::path file = ScratchDir() / name;
  WriteFile(file, std::string(reinterpret_cast<const char*>(data), size));
  return file;
}

void Report(const std::string& outcome) {
  static const bool verbose = std::getenv("ROADCALIB_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "%s\n", outcome.c_str());
}

void Require(bool condition, const std::string& what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz check failed: %s\n", what.c_str());
  std::abort();
}

void RequireFiniteDrive(const Drive& drive) {
  for (const Eigen::Isometry3d& T : drive.trajectory.poses()) {
    Require(T.matrix().allFinite(), "a pose of the loaded trajectory is not finite");
  }
  for (const LidarSensor& lidar : drive.lidars) {
    Require(lidar.T_vehicle_lidar.matrix().allFinite(), "T_vehicle_lidar is not finite");
  }
  Require(drive.initial_T_cam_vehicle.matrix().allFinite(), "the initial guess is not finite");
  if (drive.ground_truth_T_cam_vehicle) {
    Require(drive.ground_truth_T_cam_vehicle->matrix().allFinite(),
            "the ground truth is not finite");
  }
}

}  // namespace roadcalib::fuzz
