// One SHA-256 over the files a calibration reads from its drive, for the record's provenance: two
// results with the same digest came from the same images, scans and trajectory, byte for byte.
#pragma once

#include <cstdint>
#include <string>

#include "calib/io/drive.h"

namespace roadcalib {

struct InputDigest {
  std::string sha256;       // lower-case hex, empty when not computed
  std::size_t files = 0;    // how many files went into it
  std::uintmax_t bytes = 0;  // their total size
};

// Hashes, in the drive's order, each file's path relative to the drive folder and then its
// bytes: every frame's image and its partner's, every scan file, the trajectory file. A file
// named twice (KITTI's oxts serve both trajectory and time stamps) counts once. Throws
// InputError naming a file that cannot be read.
InputDigest DigestDriveInputs(const Drive& drive);

// "sha256 HEX over N files (X MB)", or "not recorded" for an empty digest.
std::string Describe(const InputDigest& digest);

}  // namespace roadcalib
