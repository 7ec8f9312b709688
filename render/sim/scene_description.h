// The procedural road scene as a scene file describes it (assets/scenes/*.yaml).
//
// Road coordinates: s is the arc length along the centreline (metres from its start), d the
// signed lateral offset from it (metres, positive to the left of the driving direction). The
// centreline starts at the world origin heading along +x; the road surface lies at z = 0.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace roadcalib::sim {

// One piece of the centreline: straight when curvature is 0, else an arc (curvature > 0 turns
// left, 1 / radius).
struct CenterlineSegment {
  double length_m = 0.0;
  double curvature_per_m = 0.0;
};

struct RoadLayout {
  std::vector<CenterlineSegment> centerline;
  double width_left_m = 5.5;   // centreline to the left curb
  double width_right_m = 5.5;  // centreline to the right curb
  double curb_height_m = 0.15;
  double sidewalk_width_m = 3.0;
  // Markings are solid slabs this thick (thermoplastic: 1.5-3 mm, paint: under 1 mm). The camera
  // sees a marking's top, which a map flattened onto the road plane does not have: a thickness t
  // moves its far edges by about D t / h along the road (D the distance, h the camera height).
  double paint_thickness_m = 0.002;
};

// A painted line along the road at offset d, solid or dashed, over s in [from_m, to_m].
struct LineMarking {
  double offset_m = 0.0;
  double width_m = 0.15;
  bool dashed = false;
  double dash_m = 3.0;
  double gap_m = 6.0;
  double from_m = 0.0;
  double to_m = -1.0;  // < 0: to the end of the road
};

// A zebra crossing: stripes along s, repeated across the whole road width, starting at at_m.
struct Crosswalk {
  double at_m = 0.0;
  double depth_m = 4.0;   // extent along s
  double stripe_m = 0.5;  // stripe width across the road
  double gap_m = 0.5;
};

// A stop line across the lanes between two offsets.
struct StopLine {
  double at_m = 0.0;
  double width_m = 0.4;
  double from_offset_m = -5.5;
  double to_offset_m = 0.0;
};

enum class ArrowKind { kStraight, kLeft, kRight };

// A lane arrow pointing in the driving direction (+s) or -s when `reverse`.
struct Arrow {
  double at_m = 0.0;
  double offset_m = -1.75;
  double length_m = 5.0;
  ArrowKind kind = ArrowKind::kStraight;
  bool reverse = false;
};

// A side road leaving the main road at s = at_m on one side: asphalt instead of curb,
// sidewalk and buildings over its width.
struct Junction {
  double at_m = 0.0;
  int side = 1;  // +1 left, -1 right
  double width_m = 9.0;
  double length_m = 30.0;
};

struct BuildingRows {
  bool left = true;
  bool right = true;
  double setback_m = 0.5;  // behind the sidewalk
  double min_height_m = 6.0;
  double max_height_m = 18.0;
  double min_width_m = 8.0;  // frontage along s
  double max_width_m = 20.0;
  double min_gap_m = 1.0;
  double max_gap_m = 6.0;
  double depth_m = 10.0;
};

// Objects placed every spacing_m along both sidewalks, starting at phase_m.
struct PoleRows {
  double spacing_m = 25.0;
  double phase_m = 10.0;
  double height_m = 6.0;
};

struct TreeRows {
  double spacing_m = 14.0;
  double phase_m = 4.0;
  double trunk_height_m = 2.5;
  double crown_radius_m = 1.6;
};

struct ParkedBox {
  double at_m = 0.0;
  int side = -1;  // +1 left, -1 right; placed against that curb
  double length_m = 4.5;
  double width_m = 1.8;
  double height_m = 1.5;
};

// A vehicle in traffic: a box that moves along the road at a constant speed and lane offset. Its
// centre is at arc length at_m + speed_mps * t at time t (s from the drive's start), so a car that
// follows the simulated vehicle starts behind it at about its speed, an oncoming one drives at a
// negative speed in the other lane, and one that overtakes is faster and changes lanes.
struct MovingCar {
  double at_m = 0.0;  // may lie before the road's start or past its end
  double offset_m = -1.75;
  double speed_mps = 10.0;  // along +s; < 0: the other way
  double length_m = 4.5;
  double width_m = 1.8;
  double height_m = 1.5;
  double clearance_m = 0.3;  // body above the road: beams pass under it
  // A lane change: from change_at_s on, the offset moves to change_to_m over change_s seconds.
  double change_at_s = -1.0;  // < 0: none
  double change_to_m = 0.0;
  double change_s = 1.0;
};

struct Sun {
  double azimuth_deg = 120.0;  // direction towards the sun, counter-clockwise from world +x
  double elevation_deg = 35.0;
};

struct SceneDescription {
  std::string name;
  std::uint64_t seed = 1;  // the scene's own seed: building sizes, textures
  RoadLayout road;
  double drive_offset_m = -1.75;  // lateral offset of the vehicle's path (right-hand traffic)
  std::vector<LineMarking> lines;
  std::vector<Crosswalk> crosswalks;
  std::vector<StopLine> stop_lines;
  std::vector<Arrow> arrows;
  std::vector<Junction> junctions;
  BuildingRows buildings;
  PoleRows poles;
  TreeRows trees;
  std::vector<ParkedBox> parked;
  std::vector<MovingCar> traffic;
  Sun sun;

  double LengthM() const;
};

// Reads a scene file; throws InputError naming the file and the field (for example
// "field 'road.width_left_m': expected a number > 0") for anything malformed or unknown.
SceneDescription LoadSceneDescription(const std::filesystem::path& file);
// The same from YAML text; `file` only names the source in errors.
SceneDescription ParseSceneDescription(const std::string& yaml_text,
                                       const std::filesystem::path& file);

}  // namespace roadcalib::sim
