// Local-map build speed and memory (issue 4's budget: a 5M-point map in seconds, well under
// 2 GB): KITTI drive 0009 whole, 51 HDL-64E scans of about 120k points, 6M points.
// Run: build/experiments/benchmarks/map_benchmark
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "calib/io/kitti_raw.h"
#include "calib/map/local_map.h"

namespace {

using namespace roadcalib;

void BM_BuildLocalMapKitti0009(benchmark::State& state) {
  const Drive drive = LoadKittiRawDrive(std::filesystem::path(ROADCALIB_SHARED_DATA_DIR) /
                                            "kitti_raw/2011_09_26/2011_09_26_drive_0009_sync",
                                        DriveLoadOptions{});
  LocalMapOptions options;
  options.window_behind_m = 1000.0;  // every scan
  options.window_ahead_m = 1000.0;
  std::size_t points = 0;
  for (auto _ : state) {
    const LocalMap map = BuildLocalMap(drive, {drive.frames[0].timestamp_s}, options);
    points = map.points.size();
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["map_points"] = static_cast<double>(points);
  state.counters["max_rss_MiB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_BuildLocalMapKitti0009)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
