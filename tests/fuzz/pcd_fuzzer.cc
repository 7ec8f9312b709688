// PCD scans (ASCII or binary, through PCL): ReadScanFile with kPcd, which is ReadPcdScan and the
// finiteness check.
#include "calib/io/scan_file.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadcalib;
  const auto file = fuzz::WriteInput(data, size, "scan.pcd");
  fuzz::ParseOrReject([&] {
    const LidarScan scan = ReadScanFile(file, ScanFileFormat::kPcd);
    fuzz::Require(scan.intensity.size() == scan.size(), "one intensity per point");
    fuzz::Require(!scan.HasPointTime() || scan.time_offset_s.size() == scan.size(),
                  "one time per point, or none");
  });
  return 0;
}
