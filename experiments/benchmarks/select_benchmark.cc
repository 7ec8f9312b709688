// Image selection (stereo analysis of every frame, then the choice of K) over a simulated
// 100-image drive at the rig's full 1280x560 resolution, full-size and sub-sampled matching.
// The drive is simulated once into a scratch folder (10 s at 10 Hz). Measures; never asserts.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "calib/io/native_drive.h"
#include "calib/stereo/stereo_analysis.h"
#include "render/sim/simulate.h"

namespace {

const roadcalib::Drive& HundredImageDrive() {
  static const roadcalib::Drive drive = [] {
    roadcalib::sim::SimulationOptions options;
    options.scene_file =
        std::filesystem::path(ROADCALIB_SOURCE_DIR) / "assets/scenes/straight_crosswalk.yaml";
    options.out_folder = std::filesystem::temp_directory_path() / "roadcalib_select_benchmark";
    options.overwrite = true;
    options.duration_s = 10.0;
    options.start_m = 5.0;
    const roadcalib::sim::SimulationResult result = roadcalib::sim::Simulate(options);
    return roadcalib::LoadNativeDrive(result.folder, roadcalib::DriveLoadOptions{});
  }();
  return drive;
}

void BM_SelectImages(benchmark::State& state) {
  const roadcalib::Drive& drive = HundredImageDrive();
  roadcalib::SelectionOptions options;
  options.analysis.disparity.downscale = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const roadcalib::ImageSelection selection = roadcalib::SelectImages(drive, options);
    benchmark::DoNotOptimize(selection.selected.data());
    state.counters["images"] = static_cast<double>(selection.images.size());
  }
}
BENCHMARK(BM_SelectImages)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
