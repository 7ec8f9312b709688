#include "render/sim/scene_description.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "calib/io/input_error.h"
#include "render/common/angles.h"

namespace roadcalib::sim {
namespace {

namespace fs = std::filesystem;

std::string Shown(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

// A YAML node with the dotted name of where it sits, so that every error names its field.
class Field {
 public:
  Field(YAML::Node node, std::string name, const fs::path* file)
      : node_(std::move(node)), name_(std::move(name)), file_(file) {}

  [[noreturn]] void Fail(const std::string& problem) const {
    throw InputError(*file_, "field '" + name_ + "': " + problem);
  }
  const std::string& name() const { return name_; }
  bool Has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }
  Field Child(const std::string& key) const {
    return {node_.IsMap() ? node_[key] : YAML::Node(), name_.empty() ? key : name_ + "." + key,
            file_};
  }
  Field Required(const std::string& key) const {
    if (!Has(key)) {
      throw InputError(*file_, "missing field '" + (name_.empty() ? key : name_ + "." + key) + "'");
    }
    return Child(key);
  }
  // Rejects keys other than `allowed`, so that a misspelt field is not silently ignored.
  void ExpectMap(std::initializer_list<const char*> allowed) const {
    if (!node_.IsMap()) Fail("expected a map");
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      bool known = false;
      std::string list;
      for (const char* name : allowed) {
        known = known || key == name;
        list += std::string(list.empty() ? "" : ", ") + name;
      }
      if (!known) {
        throw InputError(*file_, "unknown field '" + (name_.empty() ? key : name_ + "." + key) +
                                     "' (expected one of: " + list + ")");
      }
    }
  }
  std::vector<Field> Elements() const {
    std::vector<Field> elements;
    if (!node_.IsDefined() || node_.IsNull()) return elements;
    if (!node_.IsSequence()) Fail("expected a list");
    for (std::size_t i = 0; i < node_.size(); ++i) {
      elements.push_back({node_[i], name_ + "[" + std::to_string(i) + "]", file_});
    }
    return elements;
  }
  double Number() const {
    if (!node_.IsScalar()) Fail("expected a number");
    try {
      const double value = node_.as<double>();
      if (!std::isfinite(value)) Fail("expected a finite number");
      return value;
    } catch (const YAML::Exception&) {
      Fail("expected a number, got '" + node_.Scalar() + "'");
    }
  }
  std::string Text() const {
    if (!node_.IsScalar()) Fail("expected a string");
    return node_.Scalar();
  }
  bool Flag() const {
    try {
      return node_.as<bool>();
    } catch (const YAML::Exception&) {
      Fail("expected true or false");
    }
  }

  // Reads an optional number into *value (keeping its default when absent), checked to lie
  // in [lo, hi].
  void Read(const std::string& key, double* value, double lo, double hi) const {
    if (!Has(key)) return;
    const Field field = Child(key);
    const double v = field.Number();
    if (v < lo || v > hi)
      field.Fail("expected a number in [" + Shown(lo) + ", " + Shown(hi) + "], got " + Shown(v));
    *value = v;
  }
  void ReadRequired(const std::string& key, double* value, double lo, double hi) const {
    Required(key);
    Read(key, value, lo, hi);
  }
  void ReadFlag(const std::string& key, bool* value) const {
    if (Has(key)) *value = Child(key).Flag();
  }
  // An optional [min, max] pair.
  void ReadRange(const std::string& key, double* min_value, double* max_value, double lo,
                 double hi) const {
    if (!Has(key)) return;
    const Field field = Child(key);
    const std::vector<Field> pair = field.Elements();
    if (pair.size() != 2) field.Fail("expected [min, max]");
    const double a = pair[0].Number();
    const double b = pair[1].Number();
    if (a > b || a < lo || b > hi) {
      field.Fail("expected [min, max] with " + Shown(lo) + " <= min <= max <= " + Shown(hi));
    }
    *min_value = a;
    *max_value = b;
  }
  int Side(const std::string& key) const {
    const Field field = Required(key);
    const std::string text = field.Text();
    if (text == "left") return 1;
    if (text == "right") return -1;
    field.Fail("expected 'left' or 'right', got '" + text + "'");
  }

 private:
  YAML::Node node_;
  std::string name_;
  const fs::path* file_;
};

constexpr double kBig = 1e4;

void ParseRoad(const Field& road, SceneDescription* scene) {
  road.ExpectMap({"centerline", "width_left_m", "width_right_m", "curb_height_m",
                  "sidewalk_width_m", "paint_thickness_m"});
  for (const Field& piece : road.Required("centerline").Elements()) {
    piece.ExpectMap({"straight_m", "arc"});
    CenterlineSegment segment;
    if (piece.Has("straight_m")) {
      piece.ReadRequired("straight_m", &segment.length_m, 0.1, kBig);
    } else if (piece.Has("arc")) {
      const Field arc = piece.Child("arc");
      arc.ExpectMap({"radius_m", "angle_deg"});
      double radius_m = 0.0;
      double angle_deg = 0.0;
      arc.ReadRequired("radius_m", &radius_m, 5.0, kBig);
      arc.ReadRequired("angle_deg", &angle_deg, -180.0, 180.0);
      if (angle_deg == 0.0) arc.Child("angle_deg").Fail("expected a non-zero angle");
      segment.length_m = radius_m * std::abs(angle_deg) * kDegToRad;
      segment.curvature_per_m = (angle_deg > 0 ? 1.0 : -1.0) / radius_m;
    } else {
      piece.Fail("expected {straight_m: LENGTH} or {arc: {radius_m: R, angle_deg: A}}");
    }
    scene->road.centerline.push_back(segment);
  }
  if (scene->road.centerline.empty()) road.Child("centerline").Fail("expected at least one piece");
  road.Read("width_left_m", &scene->road.width_left_m, 1.0, 30.0);
  road.Read("width_right_m", &scene->road.width_right_m, 1.0, 30.0);
  road.Read("curb_height_m", &scene->road.curb_height_m, 0.0, 0.5);
  road.Read("sidewalk_width_m", &scene->road.sidewalk_width_m, 0.5, 20.0);
  road.Read("paint_thickness_m", &scene->road.paint_thickness_m, 0.0005, 0.01);
}

void ParseMarkings(const Field& root, SceneDescription* scene) {
  for (const Field& f : root.Child("lines").Elements()) {
    f.ExpectMap({"offset_m", "width_m", "dashed", "dash_m", "gap_m", "from_m", "to_m"});
    LineMarking line;
    f.ReadRequired("offset_m", &line.offset_m, -30.0, 30.0);
    f.Read("width_m", &line.width_m, 0.05, 1.0);
    f.ReadFlag("dashed", &line.dashed);
    f.Read("dash_m", &line.dash_m, 0.2, 50.0);
    f.Read("gap_m", &line.gap_m, 0.2, 50.0);
    f.Read("from_m", &line.from_m, 0.0, kBig);
    f.Read("to_m", &line.to_m, 0.0, kBig);
    scene->lines.push_back(line);
  }
  for (const Field& f : root.Child("crosswalks").Elements()) {
    f.ExpectMap({"at_m", "depth_m", "stripe_m", "gap_m"});
    Crosswalk crosswalk;
    f.ReadRequired("at_m", &crosswalk.at_m, 0.0, kBig);
    f.Read("depth_m", &crosswalk.depth_m, 1.0, 10.0);
    f.Read("stripe_m", &crosswalk.stripe_m, 0.2, 2.0);
    f.Read("gap_m", &crosswalk.gap_m, 0.2, 2.0);
    scene->crosswalks.push_back(crosswalk);
  }
  for (const Field& f : root.Child("stop_lines").Elements()) {
    f.ExpectMap({"at_m", "width_m", "from_offset_m", "to_offset_m"});
    StopLine stop;
    f.ReadRequired("at_m", &stop.at_m, 0.0, kBig);
    f.Read("width_m", &stop.width_m, 0.1, 2.0);
    f.Read("from_offset_m", &stop.from_offset_m, -30.0, 30.0);
    f.Read("to_offset_m", &stop.to_offset_m, -30.0, 30.0);
    if (stop.from_offset_m >= stop.to_offset_m) f.Fail("expected from_offset_m < to_offset_m");
    scene->stop_lines.push_back(stop);
  }
  for (const Field& f : root.Child("arrows").Elements()) {
    f.ExpectMap({"at_m", "offset_m", "length_m", "kind", "reverse"});
    Arrow arrow;
    f.ReadRequired("at_m", &arrow.at_m, 0.0, kBig);
    f.Read("offset_m", &arrow.offset_m, -30.0, 30.0);
    f.Read("length_m", &arrow.length_m, 1.0, 10.0);
    f.ReadFlag("reverse", &arrow.reverse);
    if (f.Has("kind")) {
      const Field kind = f.Child("kind");
      const std::string text = kind.Text();
      if (text == "straight") {
        arrow.kind = ArrowKind::kStraight;
      } else if (text == "left") {
        arrow.kind = ArrowKind::kLeft;
      } else if (text == "right") {
        arrow.kind = ArrowKind::kRight;
      } else {
        kind.Fail("expected 'straight', 'left' or 'right', got '" + text + "'");
      }
    }
    scene->arrows.push_back(arrow);
  }
}

void ParseStructures(const Field& root, SceneDescription* scene) {
  for (const Field& f : root.Child("junctions").Elements()) {
    f.ExpectMap({"at_m", "side", "width_m", "length_m"});
    Junction junction;
    f.ReadRequired("at_m", &junction.at_m, 0.0, kBig);
    junction.side = f.Side("side");
    f.Read("width_m", &junction.width_m, 3.0, 40.0);
    f.Read("length_m", &junction.length_m, 5.0, 200.0);
    scene->junctions.push_back(junction);
  }
  if (root.Has("buildings")) {
    const Field f = root.Child("buildings");
    f.ExpectMap({"left", "right", "setback_m", "height_m", "width_m", "gap_m", "depth_m"});
    BuildingRows& b = scene->buildings;
    f.ReadFlag("left", &b.left);
    f.ReadFlag("right", &b.right);
    f.Read("setback_m", &b.setback_m, 0.0, 50.0);
    f.ReadRange("height_m", &b.min_height_m, &b.max_height_m, 1.0, 200.0);
    f.ReadRange("width_m", &b.min_width_m, &b.max_width_m, 2.0, 200.0);
    f.ReadRange("gap_m", &b.min_gap_m, &b.max_gap_m, 0.0, 100.0);
    f.Read("depth_m", &b.depth_m, 1.0, 100.0);
  }
  if (root.Has("poles")) {
    const Field f = root.Child("poles");
    f.ExpectMap({"spacing_m", "phase_m", "height_m"});
    f.Read("spacing_m", &scene->poles.spacing_m, 2.0, kBig);
    f.Read("phase_m", &scene->poles.phase_m, 0.0, kBig);
    f.Read("height_m", &scene->poles.height_m, 1.0, 30.0);
  }
  if (root.Has("trees")) {
    const Field f = root.Child("trees");
    f.ExpectMap({"spacing_m", "phase_m", "trunk_height_m", "crown_radius_m"});
    f.Read("spacing_m", &scene->trees.spacing_m, 2.0, kBig);
    f.Read("phase_m", &scene->trees.phase_m, 0.0, kBig);
    f.Read("trunk_height_m", &scene->trees.trunk_height_m, 0.5, 10.0);
    f.Read("crown_radius_m", &scene->trees.crown_radius_m, 0.3, 5.0);
  }
  for (const Field& f : root.Child("parked").Elements()) {
    f.ExpectMap({"at_m", "side", "length_m", "width_m", "height_m"});
    ParkedBox box;
    f.ReadRequired("at_m", &box.at_m, 0.0, kBig);
    box.side = f.Side("side");
    f.Read("length_m", &box.length_m, 0.5, 20.0);
    f.Read("width_m", &box.width_m, 0.5, 4.0);
    f.Read("height_m", &box.height_m, 0.3, 5.0);
    scene->parked.push_back(box);
  }
  for (const Field& f : root.Child("traffic").Elements()) {
    f.ExpectMap({"at_m", "offset_m", "speed_mps", "length_m", "width_m", "height_m",
                 "clearance_m", "change_at_s", "change_to_m", "change_s"});
    MovingCar car;
    f.ReadRequired("at_m", &car.at_m, -kBig, kBig);
    f.Read("offset_m", &car.offset_m, -50.0, 50.0);
    f.Read("speed_mps", &car.speed_mps, -60.0, 60.0);
    f.Read("length_m", &car.length_m, 0.5, 20.0);
    f.Read("width_m", &car.width_m, 0.5, 4.0);
    f.Read("height_m", &car.height_m, 0.5, 5.0);
    f.Read("clearance_m", &car.clearance_m, 0.0, 1.0);
    f.Read("change_at_s", &car.change_at_s, 0.0, kBig);
    f.Read("change_to_m", &car.change_to_m, -50.0, 50.0);
    f.Read("change_s", &car.change_s, 0.1, 30.0);
    if (car.clearance_m >= car.height_m) f.Child("clearance_m").Fail("must be below height_m");
    scene->traffic.push_back(car);
  }
  if (root.Has("sun")) {
    const Field f = root.Child("sun");
    f.ExpectMap({"azimuth_deg", "elevation_deg"});
    f.Read("azimuth_deg", &scene->sun.azimuth_deg, -360.0, 360.0);
    f.Read("elevation_deg", &scene->sun.elevation_deg, 5.0, 90.0);
  }
}

SceneDescription Parse(const YAML::Node& node, const fs::path& file) {
  const Field root(node, "", &file);
  if (!node.IsMap()) throw InputError(file, "a scene file must be a YAML map");
  root.ExpectMap({"name", "seed", "road", "drive_offset_m", "lines", "crosswalks", "stop_lines",
                  "arrows", "junctions", "buildings", "poles", "trees", "parked", "traffic",
                  "sun"});
  SceneDescription scene;
  scene.name = root.Required("name").Text();
  if (scene.name.empty() || scene.name.find_first_of(" /\\") != std::string::npos) {
    root.Child("name").Fail("expected a non-empty name without spaces or slashes");
  }
  if (root.Has("seed")) {
    double seed = 0.0;
    root.Read("seed", &seed, 0.0, 4e9);
    scene.seed = static_cast<std::uint64_t>(seed);
  }
  ParseRoad(root.Required("road"), &scene);
  root.Read("drive_offset_m", &scene.drive_offset_m, -scene.road.width_right_m + 1.0,
            scene.road.width_left_m - 1.0);
  ParseMarkings(root, &scene);
  ParseStructures(root, &scene);
  return scene;
}

}  // namespace

double SceneDescription::LengthM() const {
  double length = 0.0;
  for (const CenterlineSegment& segment : road.centerline) length += segment.length_m;
  return length;
}

SceneDescription ParseSceneDescription(const std::string& yaml_text, const fs::path& file) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw InputError(file, std::string("not valid YAML: ") + error.what());
  }
  return Parse(node, file);
}

SceneDescription LoadSceneDescription(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "scene file is missing or unreadable");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseSceneDescription(text.str(), file);
}

}  // namespace roadcalib::sim
