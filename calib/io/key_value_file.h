// The "key: v1 v2 ..." text files of KITTI calibrations (calib_cam_to_cam.txt, calib.txt, ...).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>

namespace roadcalib {

class KeyValueFile {
 public:
  // Reads the file; throws InputError when it is missing, has a line without "key:" or names a
  // key twice (which of the two would count is not the file's to say).
  static KeyValueFile Read(const std::filesystem::path& file);

  bool Has(const std::string& key) const { return values_.count(key) > 0; }
  // The value of `key` as a rows x cols matrix, filled row by row; throws InputError naming the
  // file and key when the key is missing or does not hold exactly rows*cols numbers.
  Eigen::MatrixXd Matrix(const std::string& key, int rows, int cols) const;
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::map<std::string, std::string> values_;
};

}  // namespace roadcalib
