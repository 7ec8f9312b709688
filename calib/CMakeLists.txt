# roadcalib_calib: the drive data model and loaders (calib/io), the local map (calib/map); later
# stereo analysis, costs, optimiser and the Calibrator pipeline.
roadcalib_add_library(roadcalib_calib SOURCES
  calibration_json.cc
  verdict.cc
  self_checks.cc
  calibration_options.cc
  calibration_problem.cc
  calibrator.cc
  cost/cost_function.cc
  cost/cost_image.cc
  cost/edge_alignment_cost.cc
  cost/nid_cost.cc
  cost/plane_fitting_cost.cc
  cost/geometry_alignment_cost.cc
  cost/travel_direction_cost.cc
  io/drive.cc
  io/drive_load_options.cc
  io/drive_summary.cc
  io/extrinsic_file.cc
  io/extrinsic_formats.cc
  io/input_digest.cc
  io/key_value_file.cc
  io/kitti_common.cc
  io/kitti_odometry.cc
  io/kitti_raw.cc
  io/lidar_scan.cc
  io/load_drive.cc
  io/native_drive.cc
  io/output_folder.cc
  io/plausibility.cc
  io/pcd_scan.cc
  io/scan_file.cc
  io/trajectory.cc
  io/yaml_field.cc
  map/free_space_filter.cc
  map/intensity_smoothing.cc
  map/laser_gain.cc
  map/local_map.cc
  map/voxel_grid.cc
  map/plane_fit.cc
  map/road_points.cc
  map/odometry_refinement.cc
  map/road_levelling.cc
  map/scan_registration.cc
  map/disc_index.cc
  map/surface_discs.cc
  optim/extrinsic_perturbation.cc
  optim/minimizer.cc
  optim/parabola_fit.cc
  stereo/disparity.cc
  stereo/image_selection.cc
  stereo/road_plane.cc
  stereo/photometric_plane.cc
  stereo/road_profile.cc
  stereo/stereo_analysis.cc
  stereo/stereo_drawing.cc
  stereo/stereo_motion.cc
  stereo/stereo_points.cc
  stereo/vanishing_point.cc
)
target_link_libraries(roadcalib_calib
  PUBLIC roadcalib_render Eigen3::Eigen opencv_core
  PRIVATE opencv_imgcodecs opencv_imgproc opencv_calib3d opencv_video yaml-cpp pcl_common pcl_io pcl_features
          pcl_search pcl_kdtree pcl_segmentation pcl_registration TBB::tbb NLopt::nlopt fmt::fmt
          OpenSSL::Crypto
  PUBLIC nlohmann_json::nlohmann_json)
