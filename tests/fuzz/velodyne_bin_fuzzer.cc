// KITTI velodyne .bin scans (and the native drive's 5-float variant): ReadScanFile.
#include "calib/io/scan_file.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadcalib;
  const auto file = fuzz::WriteInput(data, size, "scan.bin");
  for (const ScanFileFormat format : {ScanFileFormat::kBinXyzi, ScanFileFormat::kBinXyzit}) {
    fuzz::ParseOrReject([&] {
      const LidarScan scan = ReadScanFile(file, format);
      fuzz::Require(scan.intensity.size() == scan.size(), "one intensity per point");
    });
  }
  return 0;
}
