#include "calib/map/free_space_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <utility>

namespace roadcalib {
namespace {

// A LiDAR 1.7 m above a flat road, driving along +x at 10 m/s, looking back (azimuth 90..270),
// with a car (a box) that follows it 15 m behind in its lane. A bright stripe (a marking) lies
// 1.5 m to the left of the path. Each sweep's returns: the nearest of the road and the car.
constexpr double kSpeed = 10.0;
constexpr double kHeight = 1.7;
constexpr double kFollowM = 15.0;

struct Box {
  Eigen::Vector3d min;
  Eigen::Vector3d max;
};

std::optional<double> HitBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& box) {
  double t0 = 0.0;
  double t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < box.min[a] || o[a] > box.max[a]) return std::nullopt;
      continue;
    }
    double ta = (box.min[a] - o[a]) / d[a];
    double tb = (box.max[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

struct Sweep {
  LidarScan scan;                // LiDAR frame (= world orientation, origin at the LiDAR)
  Eigen::Vector3d origin;        // LiDAR position in the world
  std::vector<bool> is_car;      // which returns hit the car (or the fence)
};

// A mesh fence beside the path (the plane y = kFenceY, 0.2-2 m high): it stops a beam with
// this probability, the same in every sweep, and lets the others through to the ground behind.
constexpr double kFenceY = -4.0;
constexpr int kFenceStopPercent = 40;

bool FenceStops(int ring, int column, int sweep) {
  const unsigned hash = static_cast<unsigned>(ring * 73856093) ^
                        static_cast<unsigned>(column * 19349663) ^
                        static_cast<unsigned>(sweep * 83492791);
  return static_cast<int>((hash * 2654435761U) >> 16) % 100 < kFenceStopPercent;
}

std::optional<double> HitFence(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  if (d.y() >= -1e-9) return std::nullopt;
  const double t = (kFenceY - o.y()) / d.y();
  const Eigen::Vector3d p = o + t * d;
  if (p.z() < 0.2 || p.z() > 2.0) return std::nullopt;
  return t;
}

// One sweep from `origin`: each beam's return is the nearest of the road, the car and (when
// there is one) the fence, where the fence stops it.
Sweep SimulateSweep(const Eigen::Vector3d& origin, const Box& car, bool fence = false,
                    int sweep_index = 0) {
  Sweep sweep;
  sweep.origin = origin;
  for (int ring = 0; ring < 40; ++ring) {
    const double elevation = (-24.0 + 0.6 * ring) * M_PI / 180.0;
    for (int column = 0; column <= 900; ++column) {
      const double azimuth_deg = 90.0 + 0.2 * column;
      const double azimuth = azimuth_deg * M_PI / 180.0;
      const Eigen::Vector3d d(std::cos(elevation) * std::cos(azimuth),
                              std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
      double range = std::numeric_limits<double>::infinity();
      if (d.z() < 0) range = -kHeight / d.z();
      const std::optional<double> car_range = HitBox(origin, d, car);
      bool hit_car = car_range && *car_range < range;
      if (hit_car) range = *car_range;
      const std::optional<double> fence_range = fence ? HitFence(origin, d) : std::nullopt;
      if (fence_range && *fence_range < range && FenceStops(ring, column, sweep_index)) {
        range = *fence_range;
        hit_car = true;
      }
      if (!(range < 60.0)) continue;
      const Eigen::Vector3d p = range * d;
      const Eigen::Vector3d world = origin + p;
      const bool stripe = !hit_car && std::abs(world.y() - 1.5) < 0.075;
      sweep.scan.points_lidar.push_back(p.cast<float>());
      sweep.scan.intensity.push_back(stripe ? 0.9F : 0.2F);
      sweep.is_car.push_back(hit_car);
    }
  }
  return sweep;
}

// The sweeps' beams and their points in the world, with which hit the car.
struct SweptRoad {
  std::vector<SweepBeams> beams;
  std::vector<Eigen::Vector3f> points;
  std::vector<bool> is_car;
  std::vector<bool> is_stripe;
};

SweptRoad DriveWithCar(int sweeps, const std::function<Box(const Eigen::Vector3d&)>& car_at,
                       const FreeSpaceOptions& options, bool fence = false) {
  SweptRoad drive;
  for (int k = 0; k < sweeps; ++k) {
    const Eigen::Vector3d origin(kSpeed * 0.1 * k, 0.0, kHeight);
    const Sweep sweep = SimulateSweep(origin, car_at(origin), fence, k);
    const auto pose_at = [&](double) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = origin;
      return T;
    };
    drive.beams.emplace_back(sweep.scan, std::vector<bool>(sweep.scan.size(), true), options,
                             pose_at);
    for (std::size_t i = 0; i < sweep.scan.size(); ++i) {
      drive.points.push_back((origin + sweep.scan.points_lidar[i].cast<double>()).cast<float>());
      drive.is_car.push_back(sweep.is_car[i]);
      drive.is_stripe.push_back(sweep.scan.intensity[i] > 0.5F);
    }
  }
  return drive;
}

TEST(FreeSpaceFilter, RemovesAFollowingCarsTrailAndKeepsTheRoadAndItsMarking) {
  const FreeSpaceOptions options;
  const SweptRoad drive = DriveWithCar(40, [](const Eigen::Vector3d& origin) {
    const double car_x = origin.x() - kFollowM;
    return Box{{car_x - 2.0, -0.9, 0.3}, {car_x + 2.0, 0.9, 1.5}};
  }, options);
  std::vector<bool> keep(drive.points.size(), true);
  const FreeSpaceStats stats = FindTransientPoints(drive.points, drive.beams, options, 60.0, &keep);
  std::size_t car = 0, car_kept = 0, road = 0, road_removed = 0, stripe = 0, stripe_kept = 0;
  for (std::size_t i = 0; i < drive.points.size(); ++i) {
    if (drive.is_car[i]) {
      ++car;
      car_kept += keep[i];
    } else {
      ++road;
      road_removed += !keep[i];
    }
    if (drive.is_stripe[i]) {
      ++stripe;
      stripe_kept += keep[i];
    }
  }
  ASSERT_GT(car, 2000u);
  ASSERT_GT(stripe, 200u);
  // The trail goes, except where fewer than two earlier sweeps could look under it (the first
  // two sweeps' car, 2 of 40).
  EXPECT_LT(car_kept, car / 8) << car_kept << " of " << car << " car points kept";
  EXPECT_EQ(road_removed, 0u) << road_removed << " of " << road << " road points removed";
  EXPECT_EQ(stripe_kept, stripe);
  EXPECT_EQ(stats.points_removed, car - car_kept);
}

// How many of the points that hit the car (or the fence) the filter keeps, of how many.
std::pair<std::size_t, std::size_t> ObjectPointsKept(const SweptRoad& drive,
                                                     const FreeSpaceOptions& options) {
  std::vector<bool> keep(drive.points.size(), true);
  FindTransientPoints(drive.points, drive.beams, options, 60.0, &keep);
  std::size_t object = 0, kept = 0;
  for (std::size_t i = 0; i < drive.points.size(); ++i) {
    if (!drive.is_car[i]) continue;
    ++object;
    kept += keep[i];
  }
  return {kept, object};
}

TEST(FreeSpaceFilter, KeepsAParkedCar) {
  // The car stands still beside the path: every sweep sees it where it is.
  const FreeSpaceOptions options;
  const SweptRoad drive = DriveWithCar(30, [](const Eigen::Vector3d&) {
    return Box{{-7.0, -3.5, 0.3}, {-3.0, -1.7, 1.5}};
  }, options);
  const auto [car_kept, car] = ObjectPointsKept(drive, options);
  ASSERT_GT(car, 1000u);
  // Only its lower edge, under which beams pass to the road behind it, may go.
  EXPECT_GT(car_kept, 0.8 * car) << car_kept << " of " << car << " parked-car points kept";
}

TEST(FreeSpaceFilter, KeepsAMeshFenceThatLetsSomeBeamsThrough) {
  // The fence stops 40 % of the beams that reach it in every sweep: seen through often, but in
  // every sweep some beam beside the one that passes stops on it, unlike a moving car. It is
  // static structure that the camera sees too. (The rule that looked at one column only kept
  // 35 % of it.)
  const FreeSpaceOptions options;
  const SweptRoad drive = DriveWithCar(30, [](const Eigen::Vector3d&) {
    return Box{{1000.0, 1000.0, 1000.0}, {1001.0, 1001.0, 1001.0}};  // no car
  }, options, /*fence=*/true);
  const auto [fence_kept, fence] = ObjectPointsKept(drive, options);
  ASSERT_GT(fence, 2000u);
  EXPECT_GT(fence_kept, 0.85 * fence) << fence_kept << " of " << fence << " fence points kept";
}

TEST(FreeSpaceFilter, RemovesAStreamOfOncomingCars) {
  // Oncoming cars 30 m apart at 10 m/s in the other lane: every voxel of that lane holds one car
  // after another, 3 s apart, and is free in between. (A rule that kept voxels seen there over
  // more than a second, meant for fences, kept such lanes of traffic.)
  const FreeSpaceOptions options;
  const SweptRoad drive = DriveWithCar(60, [](const Eigen::Vector3d& origin) {
    const double t = origin.x() / kSpeed;
    // The nearest car behind the LiDAR (the rear-looking LiDAR sees no other well).
    const double queue = std::floor((origin.x() + 10.0 * t) / 30.0);
    const double car_x = 30.0 * queue - 10.0 * t;
    return Box{{car_x - 2.2, 2.6, 0.3}, {car_x + 2.2, 4.4, 1.5}};
  }, options);
  const auto [car_kept, car] = ObjectPointsKept(drive, options);
  ASSERT_GT(car, 2000u);
  EXPECT_LT(car_kept, car / 20) << car_kept << " of " << car << " car points kept";
}

}  // namespace
}  // namespace roadcalib
