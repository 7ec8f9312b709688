#include "calib/io/key_value_file.h"

#include <fstream>
#include <sstream>
#include <vector>

#include "calib/io/input_error.h"

namespace roadcalib {

KeyValueFile KeyValueFile::Read(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "calibration file is missing or unreadable");
  KeyValueFile result;
  result.file_ = file;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos || colon == 0) {
      throw InputError(file, "line " + std::to_string(line_number) + " is not 'key: values'");
    }
    const std::string key = line.substr(0, colon);
    if (!result.values_.emplace(key, line.substr(colon + 1)).second) {
      throw InputError(file, "key '" + key + "' appears twice (again at line " +
                                 std::to_string(line_number) + ")");
    }
  }
  return result;
}

Eigen::MatrixXd KeyValueFile::Matrix(const std::string& key, int rows, int cols) const {
  const auto found = values_.find(key);
  if (found == values_.end()) throw InputError(file_, "missing key '" + key + "'");
  std::istringstream in(found->second);
  std::vector<double> numbers;
  std::string token;
  while (in >> token) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(token, &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (used != token.size()) {
      throw InputError(file_, "key '" + key + "' holds '" + token + "', which is not a number");
    }
    numbers.push_back(value);
  }
  if (numbers.size() != static_cast<std::size_t>(rows * cols)) {
    throw InputError(file_, "key '" + key + "' has " + std::to_string(numbers.size()) +
                                " numbers, expected " + std::to_string(rows * cols) + " (" +
                                std::to_string(rows) + "x" + std::to_string(cols) + ")");
  }
  Eigen::MatrixXd matrix(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) matrix(r, c) = numbers[static_cast<std::size_t>(r * cols + c)];
  }
  return matrix;
}

}  // namespace roadcalib
