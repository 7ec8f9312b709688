// One line of a KITTI timestamps.txt: ParseKittiTimestamp.
#include <cmath>
#include <string>

#include "calib/io/kitti_raw.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  double seconds = 0.0;
  if (roadcalib::ParseKittiTimestamp(text, &seconds)) {
    roadcalib::fuzz::Require(std::isfinite(seconds), "an accepted timestamp is not finite");
  }
  return 0;
}
