#include "calib/io/input_digest.h"

#include <openssl/evp.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "calib/io/input_error.h"

namespace roadcalib {
namespace {

using DigestContext = std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)>;

// The files in the order DigestDriveInputs hashes them, each once.
std::vector<std::filesystem::path> InputFiles(const Drive& drive) {
  std::vector<std::filesystem::path> files;
  std::set<std::filesystem::path> seen;
  auto add = [&](const std::filesystem::path& file) {
    if (!file.empty() && seen.insert(file).second) files.push_back(file);
  };
  for (const StereoFrame& frame : drive.frames) {
    add(frame.image);
    add(frame.partner_image);
  }
  for (const ScanRecord& scan : drive.scans) add(scan.file);
  // A trajectory may be a folder of files (KITTI's oxts/data, one file per pose): its regular
  // files in name order.
  std::error_code error;
  if (std::filesystem::is_directory(drive.trajectory_file, error)) {
    std::vector<std::filesystem::path> poses;
    for (const auto& entry : std::filesystem::directory_iterator(drive.trajectory_file, error)) {
      if (entry.is_regular_file(error)) poses.push_back(entry.path());
    }
    if (error) throw InputError(drive.trajectory_file, "cannot be listed to hash it: " + error.message());
    std::sort(poses.begin(), poses.end());
    for (const std::filesystem::path& pose : poses) add(pose);
  } else {
    add(drive.trajectory_file);
  }
  return files;
}

std::uintmax_t HashFile(const std::filesystem::path& file, EVP_MD_CTX* context) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot be read to hash it for the record's provenance");
  std::vector<char> buffer(1 << 20);
  std::uintmax_t bytes = 0;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got > 0) EVP_DigestUpdate(context, buffer.data(), got);
    bytes += got;
  }
  if (in.bad()) throw InputError(file, "failed while it was read to hash it");
  return bytes;
}

}  // namespace

InputDigest DigestDriveInputs(const Drive& drive) {
  DigestContext context(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  if (!context || EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("OpenSSL could not start a SHA-256");
  }
  InputDigest digest;
  for (const std::filesystem::path& file : InputFiles(drive)) {
    // The name relative to the drive, so that a copy of the drive elsewhere hashes the same,
    // and ended by a NUL so that a name cannot run into the bytes that follow it.
    const std::string name = file.lexically_relative(drive.source).generic_string();
    EVP_DigestUpdate(context.get(), name.c_str(), name.size() + 1);
    digest.bytes += HashFile(file, context.get());
    ++digest.files;
  }
  std::array<unsigned char, EVP_MAX_MD_SIZE> value{};
  unsigned int length = 0;
  EVP_DigestFinal_ex(context.get(), value.data(), &length);
  for (unsigned int i = 0; i < length; ++i) digest.sha256 += fmt::format("{:02x}", value[i]);
  return digest;
}

std::string Describe(const InputDigest& digest) {
  if (digest.sha256.empty()) return "not recorded";
  return fmt::format("sha256 {} over {} files ({:.1f} MB)", digest.sha256, digest.files,
                     static_cast<double>(digest.bytes) / 1e6);
}

}  // namespace roadcalib
