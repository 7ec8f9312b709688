// What every libFuzzer target of tests/fuzz shares: the input bytes as a file in a folder of the
// process's own, the parse run with exceptions as clean rejections, and checks on what a parser
// accepted. A crash, a sanitizer report, a hang, a leak or a failed Require() is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>

#include "calib/io/drive.h"

namespace roadcalib::fuzz {

// A fresh folder of this process's own under $TMPDIR (or /tmp), removed at exit; parallel
// fuzzer jobs never share one.
const std::filesystem::path& ScratchDir();

// Writes `text` to `file`, replacing it, creating its folder; throws when it cannot.
void WriteFile(const std::filesystem::path& file, const std::string& text);
// The fuzzer's input as ScratchDir()/name, replacing the previous input.
std::filesystem::path WriteInput(const std::uint8_t* data, std::size_t size,
                                 const std::string& name);

// Prints `outcome` to stderr when ROADCALIB_FUZZ_VERBOSE is set.
void Report(const std::string& outcome);

// Runs `parse`: an exception (InputError, or any std::exception a parser lets through) is bad
// input rejected, which is what a parser should do with most fuzzed bytes. With
// ROADCALIB_FUZZ_VERBOSE set, says what each input gave (to see what a seed reaches).
template <typename Parse>
void ParseOrReject(Parse parse) {
  try {
    parse();
    Report("accepted");
  } catch (const std::exception& error) {
    Report(std::string("rejected: ") + error.what());
  }
}

// Aborts, so that libFuzzer keeps the input, when a parser accepted something it should not have.
void Require(bool condition, const std::string& what);
// A loaded drive must hold finite poses and sensor transforms, whatever its format.
void RequireFiniteDrive(const Drive& drive);

}  // namespace roadcalib::fuzz
