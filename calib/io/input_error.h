// The one exception type for bad input: a file or folder that is missing, malformed or
// inconsistent. Its message always names the file and what was expected.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace roadcalib {

class InputError : public std::runtime_error {
 public:
  InputError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(file.string() + ": " + problem), file_(file) {}
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace roadcalib
