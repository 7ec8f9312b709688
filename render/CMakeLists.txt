# roadcalib_render: geometry conventions, camera models, Embree scenes and the renderers of the
# map into a camera.
roadcalib_add_library(roadcalib_render SOURCES
  geometry/rigid_transform.cc
  camera/pinhole_camera.cc
  embree/embree_device.cc
)
target_link_libraries(roadcalib_render PUBLIC Eigen3::Eigen PRIVATE embree TBB::tbb)
