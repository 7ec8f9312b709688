// The painted markings of a scene as mesh triangles of material kPaint: lane lines, the zebra
// crossing (its repeated stripes make the lateral cost periodic, as the paper notes; kept on
// purpose), stop lines and arrows. Each marking is a solid slab (RoadLayout::paint_thickness_m),
// its top and its sides down to the asphalt. A top alone, floating above the asphalt, let grazing
// LiDAR beams pass under its edge and return the asphalt beneath: the simulated map lost up to a
// few centimetres of paint along every edge facing the LiDAR, which biased the calibration along
// the road by about a centimetre.
#pragma once

#include "render/sim/road_centerline.h"
#include "render/sim/scene_description.h"
#include "render/sim/scene_mesh.h"

namespace roadcalib::sim {

void AddRoadMarkings(const SceneDescription& scene, const RoadCenterline& centerline,
                     SceneMesh* mesh);

}  // namespace roadcalib::sim
