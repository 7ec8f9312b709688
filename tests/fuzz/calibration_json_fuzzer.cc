// DIR/calibration.json read back by `roadcalib report DIR`: ReadCalibrationJson.
#include "calib/calibration_json.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadcalib;
  const auto file = fuzz::WriteInput(data, size, "calibration.json");
  fuzz::ParseOrReject([&] { ReadCalibrationJson(file); });
  return 0;
}
