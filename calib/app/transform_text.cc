#include "calib/app/transform_text.h"

#include <fmt/core.h>

#include "render/common/angles.h"
#include "render/geometry/rigid_transform.h"

namespace roadcalib::app {

std::string XyzRpyText(const Eigen::Isometry3d& T) {
  const Vector6d v = ToXyzRpy(T);
  return fmt::format("xyz_m [{:.4f} {:.4f} {:.4f}]  rpy_deg [{:.4f} {:.4f} {:.4f}]", v[0], v[1],
                     v[2], v[3] * kRadToDeg, v[4] * kRadToDeg, v[5] * kRadToDeg);
}

}  // namespace roadcalib::app
