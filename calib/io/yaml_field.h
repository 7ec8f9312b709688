// YAML configuration read field by field, every error naming the file and the dotted field:
// "DRIVE/drive.yaml: missing field 'camera.fx'", "...: field 'camera.width': expected a number".
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

namespace roadcalib {

class YamlField {
 public:
  YamlField(YAML::Node node, std::string name, std::filesystem::path file);
  // Parses a whole file (YAML or JSON); throws InputError when it is missing or malformed, or
  // gives a key twice in one map.
  static YamlField Load(const std::filesystem::path& file);

  [[noreturn]] void Fail(const std::string& problem) const;
  bool Has(const std::string& key) const;
  // Fails on a key of this map that is not among these, so that a misspelt option is an error
  // rather than a setting silently left at its default.
  void ExpectOnlyKeys(const std::vector<std::string>& known) const;
  YamlField operator[](const std::string& key) const;  // throws when the key is missing
  YamlField operator[](std::size_t index) const;
  std::size_t size() const { return node_.size(); }
  bool IsList() const { return node_.IsSequence(); }

  double Number() const;
  // A number that must be a whole one, at least `at_least` ("expected a whole number, 1 or
  // more"): counts and pixel sizes, which a cast would otherwise truncate without a word.
  int WholeNumber(int at_least) const;
  std::string Text() const;
  bool Flag() const;
  std::vector<double> Numbers(std::size_t count) const;
  // A sensor's pose on its vehicle written as {matrix: [16 numbers, row-major]} or
  // {xyz_m: [3], rpy_deg: [3]}; fails unless it is plausible (RigTransformProblem).
  Eigen::Isometry3d RigTransform() const;

  const std::string& name() const { return name_; }

 private:
  template <typename T>
  T As(const char* expected) const;
  Eigen::Isometry3d Plausible(const Eigen::Isometry3d& T) const;

  YAML::Node node_;
  std::string name_;
  std::filesystem::path file_;
};

}  // namespace roadcalib
