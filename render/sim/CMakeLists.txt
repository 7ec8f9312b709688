# roadcalib_sim: the synthetic drive generator (procedural road scenes, ray-traced stereo
# images, simulated LiDARs, odometry). It writes native drive folders through calib/io's
# NativeDriveWriter, so it sits above roadcalib_calib in its own target: roadcalib_render must
# stay below roadcalib_calib (dependencies point render <- calib <- sim).
roadcalib_add_library(roadcalib_sim SOURCES
  scene_description.cc
  road_centerline.cc
  materials.cc
  scene_mesh.cc
  road_markings.cc
  scene_builder.cc
  triangle_scene.cc
  traffic.cc
  sim_scene.cc
  camera_renderer.cc
  lidar_model.cc
  vehicle_path.cc
  sim_rig.cc
  simulate.cc
)
target_link_libraries(roadcalib_sim
  PUBLIC roadcalib_render roadcalib_calib Eigen3::Eigen opencv_core
  PRIVATE embree TBB::tbb yaml-cpp opencv_imgproc)
