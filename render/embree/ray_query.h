// Embree ray queries, a single one or a packet's lane, set up once for every caller. Include it
// only from .cc files: Embree's types stay out of roadcalib's public headers.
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

// The same ray as lane `lane` of a packet of eight, with no hit yet.
template <typename Vector>
void SetRayInPacket(const Vector& origin, const Vector& direction, float t_near, float t_far,
                    int lane, RTCRayHit8* packet) {
  packet->ray.org_x[lane] = static_cast<float>(origin.x());
  packet->ray.org_y[lane] = static_cast<float>(origin.y());
  packet->ray.org_z[lane] = static_cast<float>(origin.z());
  packet->ray.dir_x[lane] = static_cast<float>(direction.x());
  packet->ray.dir_y[lane] = static_cast<float>(direction.y());
  packet->ray.dir_z[lane] = static_cast<float>(direction.z());
  packet->ray.tnear[lane] = t_near;
  packet->ray.tfar[lane] = t_far;
  packet->ray.time[lane] = 0.0F;
  packet->ray.mask[lane] = std::numeric_limits<unsigned>::max();
  packet->ray.id[lane] = 0;
  packet->ray.flags[lane] = 0;
  packet->hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
  packet->hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace roadcalib
