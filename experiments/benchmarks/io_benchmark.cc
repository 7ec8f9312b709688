// Loader speed: reading a KITTI HDL-64E scan (about 120k points) with and without the azimuth
// crop, and trajectory interpolation, which the local map does once per scan (or per point when
// de-skewing). Run: build/io_benchmark
#include <benchmark/benchmark.h>

#include <random>

#include "calib/io/kitti_raw.h"
#include "render/geometry/rigid_transform.h"

namespace {

const std::filesystem::path kDrive =
    std::filesystem::path(ROADCALIB_SHARED_DATA_DIR) / "kitti_raw/2011_09_26/2011_09_26_drive_0002_sync";

void BM_ReadKittiScan(benchmark::State& state) {
  roadcalib::DriveLoadOptions options;
  if (state.range(0) == 1) options.lidar_azimuth_deg = roadcalib::AzimuthRange{90.0, 270.0};
  const roadcalib::Drive drive = roadcalib::LoadKittiRawDrive(kDrive, options);
  std::size_t points = 0;
  for (auto _ : state) {
    const roadcalib::LidarScan scan = drive.LoadScan(drive.scans.front());
    points += scan.size();
    benchmark::DoNotOptimize(scan.points_lidar.data());
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReadKittiScan)->Arg(0)->Arg(1)->ArgName("rear_crop")->Unit(benchmark::kMillisecond);

void BM_TrajectoryInterpolation(benchmark::State& state) {
  // 100 Hz odometry over 60 s, queried at random times.
  std::vector<double> times;
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 6000; ++i) {
    roadcalib::Vector6d v;
    v << i * 0.1, 0.01 * i, 0.0, 0.0, 0.0, 0.001 * i;
    times.push_back(i * 0.01);
    poses.push_back(roadcalib::FromXyzRpy(v));
  }
  const roadcalib::Trajectory trajectory(times, poses);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> t(0.0, 59.9);
  for (auto _ : state) benchmark::DoNotOptimize(trajectory.T_world_vehicle(t(rng)));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrajectoryInterpolation);

}  // namespace

BENCHMARK_MAIN();
