// Renderer speed for a 5M-point map into a 1280x560 camera (issue 4's budget): BVH build, Embree
// ray casting and the splat at full and half scale (nearest-centre and blended), and the
// visibility refresh the splat needs.
// Targets: a half-scale splat under 5 ms on 2 cores; the ray caster within 10x of the splat.
// Run: build/experiments/benchmarks/render_benchmark
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <memory>

#include "render/disc_raycaster.h"
#include "render/splat_renderer.h"
#include "render/visibility.h"
#include "tests/render/synthetic_map.h"

namespace {

using namespace roadcalib;

// A 98 m x 24 m striped road on a 2.2 cm grid (4.9M discs) with a wall across it at 40 m.
const PointMap& FiveMillionPointMap() {
  static const PointMap map = [] {
    test::StripedRoad road;
    road.x_min_m = 2.0;
    road.x_max_m = 100.0;
    road.y_min_m = -12.0;
    road.y_max_m = 12.0;
    road.spacing_m = 0.022;
    road.wall = true;
    road.wall_x_m = 40.0;
    return road.Build();
  }();
  return map;
}

PinholeCamera BenchmarkCamera() {
  return PinholeCamera{1280, 560, 800.0, 800.0, 639.5, 279.5};
}

const Eigen::Isometry3d kPose = test::RoadCameraPose_T_cam_world(6.0);

double MaxResidentMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void BM_BuildBvh(benchmark::State& state) {
  const PointMap& map = FiveMillionPointMap();
  const EmbreeDevice device;
  for (auto _ : state) {
    const DiscRaycaster raycaster(device, map);
    benchmark::DoNotOptimize(&raycaster);
  }
  state.counters["points"] = static_cast<double>(map.size());
  state.counters["max_rss_MiB"] = MaxResidentMiB();
}
BENCHMARK(BM_BuildBvh)->Unit(benchmark::kMillisecond)->Iterations(2);

struct Scene {
  EmbreeDevice device;
  DiscRaycaster raycaster{device, FiveMillionPointMap()};
  SplatRenderer splat{FiveMillionPointMap()};
  SplatRenderer blended_splat{FiveMillionPointMap(), [] {
                                SplatOptions options;
                                options.blend = true;
                                return options;
                              }()};
  Scene() {
    splat.SetVisiblePoints(FindVisiblePoints(raycaster, BenchmarkCamera(), kPose));
    blended_splat.SetVisiblePoints(FindVisiblePoints(raycaster, BenchmarkCamera(), kPose));
  }
};

Scene& SharedScene() {
  static Scene scene;
  return scene;
}

void BM_RayCast(benchmark::State& state) {
  Scene& scene = SharedScene();
  RenderOptions options;
  options.scale = 1.0 / static_cast<double>(state.range(0));
  int valid = 0;
  for (auto _ : state) valid = scene.raycaster.Render(BenchmarkCamera(), kPose, options).ValidCount();
  state.counters["valid_px"] = valid;
}
BENCHMARK(BM_RayCast)->Arg(1)->Arg(2)->ArgName("downscale")->Unit(benchmark::kMillisecond);

void BM_Splat(benchmark::State& state) {
  Scene& scene = SharedScene();
  const SplatRenderer& splat = state.range(1) != 0 ? scene.blended_splat : scene.splat;
  RenderOptions options;
  options.scale = 1.0 / static_cast<double>(state.range(0));
  int valid = 0;
  for (auto _ : state) valid = splat.Render(BenchmarkCamera(), kPose, options).ValidCount();
  state.counters["valid_px"] = valid;
  state.counters["visible_points"] = static_cast<double>(splat.VisibleCount());
}
BENCHMARK(BM_Splat)
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->ArgNames({"downscale", "blend"})
    ->Unit(benchmark::kMillisecond);

void BM_Visibility(benchmark::State& state) {
  Scene& scene = SharedScene();
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        FindVisiblePoints(scene.raycaster, BenchmarkCamera(), kPose));
  }
}
BENCHMARK(BM_Visibility)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
