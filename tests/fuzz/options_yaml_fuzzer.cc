// The calibration options file (`--config FILE`): app::ApplyOptionsFile over the defaults.
#include "calib/app/options_file.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadcalib;
  const auto file = fuzz::WriteInput(data, size, "options.yaml");
  fuzz::ParseOrReject([&] {
    CalibrationOptions options;
    app::ApplyOptionsFile(file.string(), &options);
    fuzz::Require(options.Check(), "accepted options that are not valid together");
  });
  return 0;
}
