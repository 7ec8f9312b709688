// A whole calibration on the default simulated drive (issue 6's budget: under a minute on 2
// cores): selection, map, road points, plane and lateral stages, three pyramid levels, sweeps.
// The drive is simulated once into the build tree. Run: build/experiments/benchmarks/calibration_benchmark
#include <benchmark/benchmark.h>

#include <filesystem>

#include "calib/calibrator.h"
#include "calib/io/native_drive.h"
#include "render/sim/simulate.h"

namespace {

using namespace roadcalib;

const Drive& DefaultDrive() {
  static const Drive drive = [] {
    const std::filesystem::path folder =
        std::filesystem::path(ROADCALIB_BINARY_DIR) / "benchmark_drives" / "straight_crosswalk";
    if (!std::filesystem::exists(folder / kNativeManifestName)) {
      sim::SimulationOptions options;
      options.scene_file =
          std::filesystem::path(ROADCALIB_SOURCE_DIR) / "assets/scenes/straight_crosswalk.yaml";
      options.out_folder = folder;
      options.overwrite = true;
      std::filesystem::create_directories(folder.parent_path());
      sim::Simulate(options);
    }
    return LoadNativeDrive(folder, DriveLoadOptions{});
  }();
  return drive;
}

void BM_CalibrateDefaultSimulatedDrive(benchmark::State& state) {
  const Drive& drive = DefaultDrive();
  CalibrationOptions options;
  options.sweep.enabled = state.range(0) == 1;
  CalibrationResult result;
  for (auto _ : state) result = Calibrate(drive, drive.initial_T_cam_vehicle, options);
  state.counters["evaluations"] = result.evaluations;
  for (const StageTiming& timing : result.timings) state.counters[timing.stage + " s"] = timing.seconds;
}
BENCHMARK(BM_CalibrateDefaultSimulatedDrive)->Arg(0)->Arg(1)->ArgName("sweeps")
    ->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
