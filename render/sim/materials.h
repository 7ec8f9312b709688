// Surface materials of the simulated scene. Each has a camera reflectance (visible-light
// albedo, with procedural texture) and a separate LiDAR reflectivity (near infrared): paint is
// retro-reflective and far brighter to the LiDAR than asphalt, vegetation is bright in the near
// infrared, asphalt texture and wear matter to the camera only. Camera and LiDAR contrasts thus
// differ, which is why the paper compares them with NID (eq. 9) rather than directly.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace roadcalib::sim {

enum class Material : std::uint8_t {
  kGround,   // dirt and grass beyond the built-up area
  kAsphalt,  // road surface
  kPaint,    // road markings
  kCurb,
  kSidewalk,
  kBuilding,
  kPole,
  kTrunk,
  kFoliage,
  kVehicle,  // vehicles as boxes, parked or in traffic
};

// Whether a surface counts as road for the road-mask truth (asphalt and markings).
inline bool IsRoad(Material m) { return m == Material::kAsphalt || m == Material::kPaint; }
inline bool IsPaint(Material m) { return m == Material::kPaint; }

// Where a ray met a surface, as the shading functions need it.
struct SurfacePoint {
  Material material = Material::kGround;
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
  Eigen::Vector2d uv =
      Eigen::Vector2d::Zero();  // road (s, d) on road surfaces; face (u, z) on boxes
  std::uint32_t object = 0;     // which object, for per-object variation
};

// Visible-light albedo in [0, 1].
double CameraAlbedo(const SurfacePoint& surface);
// Near-infrared reflectivity in [0, 1] (the LiDAR's view of the same surface).
double LidarReflectivity(const SurfacePoint& surface);
// Whether the surface is retro-reflective (its LiDAR return falls off little with incidence).
inline bool IsRetroReflective(Material m) { return m == Material::kPaint; }

}  // namespace roadcalib::sim
