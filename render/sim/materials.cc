#include "render/sim/materials.h"

#include <algorithm>
#include <cmath>

#include "render/sim/sim_random.h"

namespace roadcalib::sim {
namespace {

double Clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

// Fractal value noise at a base scale (metres per lattice cell), in about [0, 1].
double Fractal(double x, double y, double scale_m, std::uint64_t salt) {
  double sum = 0.0;
  double weight = 0.5;
  double total = 0.0;
  double f = 1.0 / scale_m;
  for (int octave = 0; octave < 3; ++octave) {
    sum += weight * ValueNoise(x * f, y * f, salt + static_cast<std::uint64_t>(octave));
    total += weight;
    weight *= 0.5;
    f *= 2.03;
  }
  return sum / total;
}

// Per-cell grain of size cell_m: the fine speckle of aggregate in asphalt or concrete.
double Grain(double x, double y, double cell_m, std::uint64_t salt) {
  return Uniform01(HashKey(salt, static_cast<std::uint64_t>(std::floor(x / cell_m) + 1e6),
                           static_cast<std::uint64_t>(std::floor(y / cell_m) + 1e6)));
}

// How worn paint is at a point: 0 fresh, 1 gone.
double PaintWear(const Eigen::Vector3d& p) {
  const double n = Fractal(p.x(), p.y(), 0.4, 71);
  return Clamp01((n - 0.45) * 2.2);
}

double AsphaltAlbedo(const SurfacePoint& s) {
  const Eigen::Vector3d& p = s.p_world;
  double a = 0.15;
  a += 0.06 * (Fractal(p.x(), p.y(), 2.5, 11) - 0.5);  // large patches
  a += 0.03 * (Fractal(p.x(), p.y(), 0.3, 13) - 0.5);  // blotches
  a += 0.05 * (Grain(p.x(), p.y(), 0.025, 17) - 0.5);  // aggregate
  // Repair patches: darker, sharp-edged rectangles in road coordinates.
  const double cell_s = std::floor(s.uv.x() / 9.0);
  const double cell_d = std::floor(s.uv.y() / 3.0);
  if (Uniform01(HashKey(23, static_cast<std::uint64_t>(cell_s + 1e4),
                        static_cast<std::uint64_t>(cell_d + 1e4))) < 0.12) {
    a -= 0.035;
  }
  // Polished wheel tracks 0.8 m either side of each lane's centre (lanes 3.5 m wide).
  const double lane_phase = std::fmod(std::abs(s.uv.y()), 3.5) - 1.75;
  const double track = std::exp(-std::pow((std::abs(lane_phase) - 0.8) / 0.25, 2.0));
  a += 0.025 * track;
  // Thin dark cracks where a noise field crosses a level.
  const double crack = Fractal(p.x(), p.y(), 1.2, 29);
  if (std::abs(crack - 0.5) < 0.006) a -= 0.06;
  return Clamp01(a);
}

double BuildingAlbedo(const SurfacePoint& s) {
  const double base = UniformIn(HashKey(41, s.object), 0.28, 0.62);
  const double u = s.uv.x();
  const double z = s.uv.y();
  // Windows 1.4 m wide every 3 m, 1.5 m tall every 3.2 m above a 1 m plinth.
  const double pu = std::fmod(std::abs(u), 3.0);
  const double pz = std::fmod(z, 3.2);
  const bool window = z > 1.0 && pu > 0.8 && pu < 2.2 && pz > 1.0 && pz < 2.5;
  if (window) return 0.08 + 0.05 * Uniform01(HashKey(43, s.object, static_cast<std::uint64_t>(u)));
  return Clamp01(base + 0.05 * (Fractal(s.p_world.x(), s.p_world.z(), 1.0, 47) - 0.5));
}

}  // namespace

double CameraAlbedo(const SurfacePoint& s) {
  const Eigen::Vector3d& p = s.p_world;
  switch (s.material) {
    case Material::kGround:
      return Clamp01(0.22 + 0.12 * (Fractal(p.x(), p.y(), 1.5, 3) - 0.5));
    case Material::kAsphalt:
      return AsphaltAlbedo(s);
    case Material::kPaint:
      return Clamp01(0.78 - 0.3 * PaintWear(p) + 0.04 * (Grain(p.x(), p.y(), 0.03, 5) - 0.5));
    case Material::kCurb:
      return Clamp01(0.55 + 0.05 * (Grain(p.x(), p.y() + p.z(), 0.05, 7) - 0.5));
    case Material::kSidewalk: {
      // 0.5 m paving slabs with dark joints.
      const double u = std::fmod(std::abs(s.uv.x()), 0.5);
      const double v = std::fmod(std::abs(s.uv.y()), 0.5);
      const bool joint = u < 0.02 || v < 0.02;
      return Clamp01((joint ? 0.3 : 0.46) + 0.04 * (Grain(p.x(), p.y(), 0.04, 9) - 0.5));
    }
    case Material::kBuilding:
      return BuildingAlbedo(s);
    case Material::kPole:
      return 0.32;
    case Material::kTrunk:
      return 0.2;
    case Material::kFoliage:
      return Clamp01(0.16 + 0.1 * Fractal(p.x(), p.z() + p.y(), 0.3, 53));
    case Material::kVehicle:
      return UniformIn(HashKey(59, s.object), 0.1, 0.7);
  }
  return 0.0;
}

double LidarReflectivity(const SurfacePoint& s) {
  const Eigen::Vector3d& p = s.p_world;
  switch (s.material) {
    // As a KITTI HDL-64E reads a road: asphalt about 0.3, paint only about twice that (0.5-0.6),
    // so the markings stand out far less to the LiDAR than to the camera.
    case Material::kGround:
      return 0.4;  // grass and dirt: bright in the near infrared
    case Material::kAsphalt:
      return 0.27 + 0.06 * (Fractal(p.x(), p.y(), 2.5, 11) - 0.5);  // texture barely shows
    case Material::kPaint:
      return 0.6 - 0.12 * PaintWear(p);  // glass beads: retro-reflective
    case Material::kCurb:
      return 0.4;
    case Material::kSidewalk:
      return 0.35;
    case Material::kBuilding: {
      const SurfacePoint& b = s;
      const double pu = std::fmod(std::abs(b.uv.x()), 3.0);
      const double pz = std::fmod(b.uv.y(), 3.2);
      const bool window = b.uv.y() > 1.0 && pu > 0.8 && pu < 2.2 && pz > 1.0 && pz < 2.5;
      return window ? 0.04 : UniformIn(HashKey(61, s.object), 0.25, 0.45);
    }
    case Material::kPole:
      return 0.5;
    case Material::kTrunk:
      return 0.3;
    case Material::kFoliage:
      return 0.55;
    case Material::kVehicle:
      return UniformIn(HashKey(67, s.object), 0.2, 0.8);
  }
  return 0.0;
}

}  // namespace roadcalib::sim
