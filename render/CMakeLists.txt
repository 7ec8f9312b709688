# roadcalib_render: geometry conventions, camera models, the map as Embree discs and the two
# renderers of the map into a camera (ray caster and splat).
roadcalib_add_library(roadcalib_render SOURCES
  geometry/rigid_transform.cc
  camera/pinhole_camera.cc
  embree/embree_device.cc
  map/point_map.cc
  rendered_view.cc
  disc_raycaster.cc
  splat_renderer.cc
  visibility.cc
)
target_link_libraries(roadcalib_render PUBLIC Eigen3::Eigen opencv_core PRIVATE embree TBB::tbb
                      opencv_imgproc)
