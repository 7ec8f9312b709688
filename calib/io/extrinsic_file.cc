#include "calib/io/extrinsic_file.h"

#include "calib/io/yaml_field.h"

namespace roadcalib {

Eigen::Isometry3d ReadExtrinsicFile(const std::filesystem::path& file) {
  return YamlField::Load(file)["T_cam_vehicle"].RigTransform();
}

}  // namespace roadcalib
