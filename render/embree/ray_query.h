// A single Embree ray query, set up once for every caller. Include it only from .cc files:
// Embree's types stay out of roadcalib's public headers.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <limits>

namespace roadcalib {

// A ray from `origin` along `direction` (not necessarily unit: the hit distance is in its units)
// between t_near and t_far, with no hit yet.
template <typename Vector>
RTCRayHit MakeRayQuery(const Vector& origin, const Vector& direction, float t_near, float t_far) {
  RTCRayHit query;
  query.ray.org_x = static_cast<float>(origin.x());
  query.ray.org_y = static_cast<float>(origin.y());
  query.ray.org_z = static_cast<float>(origin.z());
  query.ray.dir_x = static_cast<float>(direction.x());
  query.ray.dir_y = static_cast<float>(direction.y());
  query.ray.dir_z = static_cast<float>(direction.z());
  query.ray.tnear = t_near;
  query.ray.tfar = t_far;
  query.ray.time = 0.0F;
  query.ray.mask = std::numeric_limits<unsigned>::max();
  query.ray.id = 0;
  query.ray.flags = 0;
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return query;
}

}  // namespace roadcalib
