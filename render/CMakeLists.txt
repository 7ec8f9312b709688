# roadcalib_render: camera models and geometry conventions (later: the map as an Embree scene,
# the renderers and the simulator in render/sim).
roadcalib_add_library(roadcalib_render SOURCES
  geometry/rigid_transform.cc
  camera/pinhole_camera.cc
)
target_link_libraries(roadcalib_render PUBLIC Eigen3::Eigen)
