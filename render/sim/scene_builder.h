// Turns a scene description into its triangle mesh: ground, road surface, curbs, sidewalks,
// markings, a side road per junction, and the 3D structure (building fronts, poles, trees,
// parked boxes) that occludes the road and casts shadows on it.
#pragma once

#include "render/sim/road_centerline.h"
#include "render/sim/scene_description.h"
#include "render/sim/scene_mesh.h"

namespace roadcalib::sim {

SceneMesh BuildSceneMesh(const SceneDescription& scene, const RoadCenterline& centerline);

}  // namespace roadcalib::sim
