// The painted markings of a scene as mesh triangles of material kPaint, laid a few millimetres
// above the asphalt: lane lines, the zebra crossing (its repeated stripes make the lateral cost
// periodic, as the paper notes; kept on purpose), stop lines and arrows.
#pragma once

#include "render/sim/road_centerline.h"
#include "render/sim/scene_description.h"
#include "render/sim/scene_mesh.h"

namespace roadcalib::sim {

inline constexpr double kPaintHeightM = 0.004;

void AddRoadMarkings(const SceneDescription& scene, const RoadCenterline& centerline,
                     SceneMesh* mesh);

}  // namespace roadcalib::sim
