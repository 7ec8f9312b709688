#include "calib/io/yaml_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "calib/io/input_error.h"
#include "calib/io/plausibility.h"
#include "render/common/angles.h"
#include "render/geometry/rigid_transform.h"

namespace roadcalib {

namespace {

std::string Child(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// No options file or drive manifest holds this many values; aliases of aliases can make a short
// file hold billions, which the walk below would visit one by one.
constexpr int kMaxYamlValues = 100000;
// Nor nests this deep; an alias of its own parent (`a: &a [*a]`) nests without end.
constexpr int kMaxYamlDepth = 64;

// YAML leaves a key given twice in one map to the reader, which would take the first and drop
// the second without a word: an error instead, naming the field.
void RejectRepeatedKeys(const YAML::Node& node, const std::string& name,
                        const std::filesystem::path& file, int* budget, int depth = 0) {
  if (--*budget < 0) {
    throw InputError(file, "holds more than " + std::to_string(kMaxYamlValues) +
                               " values (aliases of aliases?): not a roadcalib file");
  }
  if (depth > kMaxYamlDepth) {
    throw InputError(file, "nests deeper than " + std::to_string(kMaxYamlDepth) +
                               " levels (an alias of its own parent?): not a roadcalib file");
  }
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      RejectRepeatedKeys(node[i], depth < 8 ? name + "[" + std::to_string(i) + "]" : name, file,
                         budget, depth + 1);
    }
  }
  if (!node.IsMap()) return;
  std::vector<std::string> keys;
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) {
      throw InputError(file, "field '" + Child(name, key) + "' is given twice");
    }
    keys.push_back(key);
    RejectRepeatedKeys(entry.second, depth < 8 ? Child(name, key) : name, file, budget, depth + 1);
  }
}

}  // namespace

YamlField::YamlField(YAML::Node node, std::string name, std::filesystem::path file)
    : node_(std::move(node)), name_(std::move(name)), file_(std::move(file)) {}

YamlField YamlField::Load(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, "file is missing");
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    int budget = kMaxYamlValues;
    RejectRepeatedKeys(root, "", file, &budget);
    return YamlField(root, "", file);
  } catch (const YAML::BadFile&) {
    throw InputError(file, "file is unreadable");
  } catch (const YAML::Exception& error) {
    throw InputError(file, std::string("not valid YAML: ") + error.what());
  }
}

void YamlField::Fail(const std::string& problem) const {
  throw InputError(file_, "field '" + name_ + "': " + problem);
}

bool YamlField::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

void YamlField::ExpectOnlyKeys(const std::vector<std::string>& known) const {
  if (!node_.IsDefined() || node_.IsNull()) return;  // an empty file or section sets nothing
  if (!node_.IsMap()) Fail("expected a map of fields");
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string list;
    for (const std::string& name : known) list += (list.empty() ? "" : ", ") + name;
    const std::string field = Child(name_, key);
    throw InputError(file_, "unknown field '" + field + "' (expected one of: " + list + ")");
  }
}

YamlField YamlField::operator[](const std::string& key) const {
  const std::string child = Child(name_, key);
  if (!Has(key)) throw InputError(file_, "missing field '" + child + "'");
  return YamlField(node_[key], child, file_);
}

YamlField YamlField::operator[](std::size_t index) const {
  return YamlField(node_[index], name_ + "[" + std::to_string(index) + "]", file_);
}

template <typename T>
T YamlField::As(const char* expected) const {
  try {
    return node_.as<T>();
  } catch (const YAML::Exception&) {
    Fail(std::string("expected ") + expected);
  }
}

Eigen::Isometry3d YamlField::Plausible(const Eigen::Isometry3d& T) const {
  if (const std::string problem = RigTransformProblem(T); !problem.empty()) Fail(problem);
  return T;
}

double YamlField::Number() const {
  const double value = As<double>("a number");
  if (!std::isfinite(value)) Fail("expected a finite number");
  return value;
}

int YamlField::WholeNumber(int at_least) const {
  const double value = Number();
  if (value != std::floor(value) || value < at_least ||
      value > std::numeric_limits<int>::max()) {
    Fail("expected a whole number, " + std::to_string(at_least) + " or more");
  }
  return static_cast<int>(value);
}

std::string YamlField::Text() const { return As<std::string>("a string"); }

bool YamlField::Flag() const { return As<bool>("true or false"); }

std::vector<double> YamlField::Numbers(std::size_t count) const {
  if (!node_.IsSequence() || node_.size() != count) {
    Fail("expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < count; ++i) values.push_back((*this)[i].Number());
  return values;
}

Eigen::Isometry3d YamlField::RigTransform() const {
  if (Has("matrix")) {
    const std::vector<double> v = (*this)["matrix"].Numbers(16);
    Eigen::Matrix4d matrix;
    for (int k = 0; k < 16; ++k) matrix(k / 4, k % 4) = v[static_cast<std::size_t>(k)];
    Eigen::Isometry3d T;
    if (!TryMakeIsometry(matrix, &T)) Fail("matrix is not a rigid transform");
    return Plausible(T);
  }
  if (Has("xyz_m") && Has("rpy_deg")) {
    const std::vector<double> xyz = (*this)["xyz_m"].Numbers(3);
    const std::vector<double> rpy = (*this)["rpy_deg"].Numbers(3);
    Vector6d v;
    v << xyz[0], xyz[1], xyz[2], rpy[0] * kDegToRad, rpy[1] * kDegToRad, rpy[2] * kDegToRad;
    return Plausible(FromXyzRpy(v));
  }
  Fail("expected a transform {matrix: [16 numbers]} or {xyz_m: [3], rpy_deg: [3]}");
}

}  // namespace roadcalib
