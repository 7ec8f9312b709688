// An extrinsic given as a file (`qa --extrinsic`, `calibrate --init`): ReadExtrinsicFile, YAML
// or JSON with T_cam_vehicle as {matrix: [16]} or {xyz_m: [3], rpy_deg: [3]}.
#include "calib/io/extrinsic_file.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadcalib;
  const auto file = fuzz::WriteInput(data, size, "extrinsic.yaml");
  fuzz::ParseOrReject([&] {
    const Eigen::Isometry3d T = ReadExtrinsicFile(file);
    fuzz::Require(T.matrix().allFinite(), "an accepted extrinsic is not finite");
    fuzz::Require(T.linear().isUnitary(1e-6), "an accepted extrinsic is not a rotation");
  });
  return 0;
}
