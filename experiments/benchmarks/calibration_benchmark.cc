// A whole calibration on the default simulated drive (issue 6's budget: under a minute on 2
// cores): selection, map, road points, plane and lateral stages, three pyramid levels, sweeps.
// And one f_sum evaluation of its five chosen images at each pyramid level, the visible set held
// (ARCHITECTURE.md's budget: about 10 ms). The drive is simulated once into the build tree.
// Run: build/experiments/benchmarks/calibration_benchmark
#include <benchmark/benchmark.h>

#include <filesystem>

#include "calib/calibration_problem.h"
#include "calib/calibrator.h"
#include "calib/io/native_drive.h"
#include "calib/optim/extrinsic_perturbation.h"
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

// f_sum at the level's scale, alternating between the simulator's truth, where the search ends,
// and a pose 1 cm and 0.05 deg off it per axis, within the visible set found at the truth, its
// ray cast at the given tenths of a ray a render pixel each way (the default 1.5, or one ray).
void BM_EvaluateFsumOfFiveImages(benchmark::State& state) {
  const Drive& drive = DefaultDrive();
  static const CalibrationProblem problem(drive, CalibrationOptions{});
  CalibrationOptions options;
  options.visibility_oversampling = static_cast<double>(state.range(1)) / 10.0;
  const PyramidLevel& level = options.schedule[static_cast<std::size_t>(state.range(0))];
  CalibrationObjective objective(problem, options.costs, level, options);
  const Eigen::Isometry3d truth = *drive.ground_truth_T_cam_vehicle;
  objective.HoldVisibilityAt(truth);
  Vector6d offset;
  offset << 0.01, 0.01, 0.01, 8.7e-4, 8.7e-4, 8.7e-4;
  const Eigen::Isometry3d poses[2] = {truth, PerturbExtrinsic(truth, offset)};
  int i = 0;
  double total = 0.0;
  for (auto _ : state) {
    total = objective.Evaluate(poses[i++ % 2]).total;
    benchmark::DoNotOptimize(total);
  }
  state.counters["scale"] = level.scale;
  state.counters["images"] = static_cast<double>(problem.images().size());
}
BENCHMARK(BM_EvaluateFsumOfFiveImages)
    ->ArgsProduct({{0, 1, 2}, {15, 10}})
    ->ArgNames({"level", "oversampling_tenths"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
