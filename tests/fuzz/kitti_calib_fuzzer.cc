// KITTI calibration text files (calib_cam_to_cam.txt, calib_velo_to_cam.txt, calib.txt, ...):
// KeyValueFile::Read, then every matrix the KITTI loaders ask it for.
#include "calib/io/key_value_file.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

struct Key {
  const char* name;
  int rows, cols;
};
constexpr Key kKeys[] = {{"R", 3, 3},         {"T", 3, 1},         {"S_rect_00", 1, 2},
                         {"R_rect_00", 3, 3}, {"P_rect_00", 3, 4}, {"P_rect_01", 3, 4},
                         {"P0", 3, 4},        {"Tr", 3, 4}};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadcalib;
  const auto file = fuzz::WriteInput(data, size, "calib.txt");
  fuzz::ParseOrReject([&] {
    const KeyValueFile calib = KeyValueFile::Read(file);
    for (const Key& key : kKeys) {
      fuzz::ParseOrReject([&] { calib.Matrix(key.name, key.rows, key.cols); });
    }
  });
  return 0;
}
