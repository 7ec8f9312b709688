// Scene files: the shipped scenes load with what they promise, and bad ones fail naming the
// field.
#include "render/sim/scene_description.h"

#include <gtest/gtest.h>

#include <string>

#include "calib/io/input_error.h"
#include "tests/render/sim/sim_test_drive.h"

namespace roadcalib::sim {
namespace {

const char* kMinimal = R"(
name: minimal
road:
  centerline:
    - straight_m: 50
)";

// The message of the InputError that parsing `yaml` throws ("" when it does not throw).
std::string ErrorOf(const std::string& yaml) {
  try {
    ParseSceneDescription(yaml, "bad.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(SceneDescription, ShippedScenesLoad) {
  const SceneDescription straight = LoadSceneDescription(test::SceneFile("straight_crosswalk"));
  EXPECT_EQ(straight.name, "straight_crosswalk");
  EXPECT_NEAR(straight.LengthM(), 120.0, 1e-9);
  EXPECT_EQ(straight.crosswalks.size(), 1u);
  EXPECT_GE(straight.lines.size(), 3u);
  EXPECT_FALSE(straight.stop_lines.empty());
  EXPECT_FALSE(straight.arrows.empty());
  EXPECT_FALSE(straight.parked.empty());

  const SceneDescription curved = LoadSceneDescription(test::SceneFile("curved_junction"));
  EXPECT_EQ(curved.junctions.size(), 1u);
  EXPECT_EQ(curved.junctions[0].side, -1);
  EXPECT_NEAR(curved.LengthM(), 120.0, 1.0);
  bool has_arc = false;
  for (const CenterlineSegment& segment : curved.road.centerline) {
    has_arc = has_arc || segment.curvature_per_m != 0.0;
  }
  EXPECT_TRUE(has_arc);

  // The straight road with nothing across it but the dash ends and arrows.
  const SceneDescription dashes = LoadSceneDescription(test::SceneFile("straight_dashes"));
  EXPECT_EQ(dashes.name, "straight_dashes");
  EXPECT_NEAR(dashes.LengthM(), straight.LengthM(), 1e-9);
  EXPECT_TRUE(dashes.crosswalks.empty());
  EXPECT_TRUE(dashes.stop_lines.empty());
  EXPECT_EQ(dashes.lines.size(), straight.lines.size());
  EXPECT_EQ(dashes.arrows.size(), straight.arrows.size());

  // ... and with nothing across it at all: solid lines only.
  const SceneDescription solid = LoadSceneDescription(test::SceneFile("straight_solid"));
  EXPECT_EQ(solid.name, "straight_solid");
  EXPECT_TRUE(solid.crosswalks.empty() && solid.stop_lines.empty() && solid.arrows.empty());
  ASSERT_EQ(solid.lines.size(), straight.lines.size());
  for (const auto& line : solid.lines) EXPECT_FALSE(line.dashed);
}

TEST(SceneDescription, DefaultsFillWhatIsLeftOut) {
  const SceneDescription scene = ParseSceneDescription(kMinimal, "minimal.yaml");
  EXPECT_EQ(scene.road.width_left_m, RoadLayout{}.width_left_m);
  EXPECT_TRUE(scene.lines.empty());
}

TEST(SceneDescription, ErrorsNameTheFileAndField) {
  const std::string base = std::string(kMinimal);
  std::string message = ErrorOf(base + "  width_left_m: wide\n");
  EXPECT_NE(message.find("bad.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("road.width_left_m"), std::string::npos) << message;
  EXPECT_NE(message.find("expected a number"), std::string::npos) << message;

  message = ErrorOf(base + "  width_left_m: -3\n");
  EXPECT_NE(message.find("road.width_left_m"), std::string::npos) << message;

  message = ErrorOf(base + "  paint_thickness_m: 0\n");  // a slab needs a thickness
  EXPECT_NE(message.find("road.paint_thickness_m"), std::string::npos) << message;

  message = ErrorOf(base + "lines:\n  - {offset_m: 0}\n  - {width_m: 0.2}\n");
  EXPECT_NE(message.find("missing field 'lines[1].offset_m'"), std::string::npos) << message;

  message = ErrorOf(base + "crosswalks:\n  - {at_m: 10, stripes: 5}\n");
  EXPECT_NE(message.find("unknown field 'crosswalks[0].stripes'"), std::string::npos) << message;

  message = ErrorOf(base + "junctions:\n  - {at_m: 10, side: up}\n");
  EXPECT_NE(message.find("junctions[0].side"), std::string::npos) << message;
  EXPECT_NE(message.find("'left' or 'right'"), std::string::npos) << message;

  message = ErrorOf("name: x\n");
  EXPECT_NE(message.find("missing field 'road'"), std::string::npos) << message;

  message = ErrorOf(base + "buildings: {height_m: [20, 5]}\n");
  EXPECT_NE(message.find("buildings.height_m"), std::string::npos) << message;

  message = ErrorOf("name: [unclosed\n");
  EXPECT_NE(message.find("not valid YAML"), std::string::npos) << message;

  EXPECT_THROW(LoadSceneDescription("/no/such/scene.yaml"), InputError);
}

}  // namespace
}  // namespace roadcalib::sim
