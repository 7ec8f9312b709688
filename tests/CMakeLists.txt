# GoogleTest suites mirroring the source folders, one program per library, run by ctest.
include(GoogleTest)

add_library(roadcalib_test_support STATIC gtest_main.cc test_support.cc)
target_include_directories(roadcalib_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(roadcalib_test_support PUBLIC
  ROADCALIB_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  ROADCALIB_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test_output")
roadcalib_target_options(roadcalib_test_support)
target_link_libraries(roadcalib_test_support PUBLIC roadcalib_render GTest::gtest Eigen3::Eigen)

function(roadcalib_add_test_program name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  roadcalib_target_options(${name})
  target_link_libraries(${name} PRIVATE roadcalib_test_support ${ARG_LIBRARIES})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# Maps of simple geometry with analytic images, shared by the renderer tests and benchmarks.
add_library(roadcalib_synthetic_map STATIC render/synthetic_map.cc)
target_include_directories(roadcalib_synthetic_map PUBLIC ${PROJECT_SOURCE_DIR})
roadcalib_target_options(roadcalib_synthetic_map)
target_link_libraries(roadcalib_synthetic_map PUBLIC roadcalib_render)

roadcalib_add_test_program(render_tests
  SOURCES
    render/rigid_transform_test.cc
    render/pinhole_camera_test.cc
    render/disc_raycaster_test.cc
    render/splat_renderer_test.cc
    render/rendered_view_test.cc
  LIBRARIES roadcalib_render roadcalib_synthetic_map opencv_core)

roadcalib_add_test_program(calib_io_tests
  SOURCES
    calib/io/trajectory_test.cc
    calib/io/lidar_scan_test.cc
    calib/io/scan_file_test.cc
    calib/io/kitti_raw_test.cc
    calib/io/kitti_odometry_test.cc
    calib/io/native_drive_test.cc
    calib/io/output_folder_test.cc
    calib/io/extrinsic_formats_test.cc
    calib/io/bad_input_test.cc
    calib/io/input_digest_test.cc
    calib/io/drive_fixtures.cc
  LIBRARIES roadcalib_calib roadcalib_report opencv_imgcodecs opencv_imgproc)

roadcalib_add_test_program(calib_map_tests
  SOURCES calib/map/local_map_test.cc calib/map/surface_discs_test.cc calib/map/sim_map_test.cc
    calib/map/road_points_test.cc calib/map/free_space_filter_test.cc calib/map/laser_gain_test.cc
    calib/map/scan_registration_test.cc calib/map/road_levelling_test.cc calib/map/voxel_grid_test.cc
  LIBRARIES roadcalib_calib roadcalib_sim_test_drives opencv_core opencv_imgcodecs opencv_imgproc)

roadcalib_add_test_program(report_tests
  SOURCES report/qa_report_test.cc report/browser.cc
  LIBRARIES roadcalib_report roadcalib_calib opencv_imgcodecs opencv_imgproc)

roadcalib_add_test_program(plots_tests
  SOURCES report/plots_test.cc report/browser_test.cc report/browser.cc
  LIBRARIES roadcalib_plots opencv_core opencv_imgcodecs)
roadcalib_enable_offscreen_gl(plots_tests)

add_library(roadcalib_sim_cost_fixture STATIC calib/cost/sim_cost_fixture.cc)
target_include_directories(roadcalib_sim_cost_fixture PUBLIC ${PROJECT_SOURCE_DIR})
roadcalib_target_options(roadcalib_sim_cost_fixture)
target_link_libraries(roadcalib_sim_cost_fixture PUBLIC roadcalib_sim_test_drives roadcalib_calib
                      opencv_imgcodecs)

roadcalib_add_test_program(calib_cost_tests
  SOURCES calib/cost/cost_terms_test.cc calib/cost/synthetic_view_cost_test.cc
    calib/cost/marking_edges_test.cc calib/cost/geometry_alignment_test.cc
  LIBRARIES roadcalib_sim_cost_fixture roadcalib_synthetic_map)

roadcalib_add_test_program(calibrator_tests
  SOURCES calib/calibrator_test.cc calib/calibration_objective_test.cc calib/real_road_cost_test.cc
  LIBRARIES roadcalib_sim_test_drives)

roadcalib_add_test_program(calib_optim_tests
  SOURCES calib/optim/minimizer_test.cc calib/optim/extrinsic_perturbation_test.cc
          calib/optim/parabola_fit_test.cc
  LIBRARIES roadcalib_calib)

roadcalib_add_test_program(app_tests
  SOURCES app/info_command_test.cc app/qa_command_test.cc app/calibrate_command_test.cc
    app/output_rule_test.cc app/run_roadcalib.cc
  LIBRARIES roadcalib_calib roadcalib_sim_test_drives)
target_compile_definitions(app_tests PRIVATE ROADCALIB_EXECUTABLE="$<TARGET_FILE:roadcalib>")
add_dependencies(app_tests roadcalib)

# The short simulated drives that suites share (each generated once per test process).
add_library(roadcalib_sim_test_drives STATIC render/sim/sim_test_drive.cc)
target_include_directories(roadcalib_sim_test_drives PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(roadcalib_sim_test_drives PRIVATE ROADCALIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
roadcalib_target_options(roadcalib_sim_test_drives)
target_link_libraries(roadcalib_sim_test_drives PUBLIC roadcalib_sim roadcalib_calib roadcalib_test_support)

roadcalib_add_test_program(sim_tests
  SOURCES
    render/sim/scene_description_test.cc
    render/sim/materials_test.cc
    render/sim/road_markings_test.cc
    render/sim/lidar_model_test.cc
    render/sim/traffic_test.cc
    render/sim/vehicle_path_test.cc
    render/sim/simulate_test.cc
    render/sim/simulate_command_test.cc
    app/run_roadcalib.cc
  LIBRARIES roadcalib_sim_test_drives opencv_imgcodecs opencv_imgproc)
target_compile_definitions(sim_tests PRIVATE ROADCALIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             ROADCALIB_EXECUTABLE="$<TARGET_FILE:roadcalib>")
add_dependencies(sim_tests roadcalib)

roadcalib_add_test_program(stereo_tests
  SOURCES
    calib/stereo/disparity_test.cc
    calib/stereo/road_profile_test.cc
    calib/stereo/vanishing_point_test.cc
    calib/stereo/image_selection_test.cc
    calib/stereo/road_plane_test.cc
    calib/stereo/photometric_plane_test.cc
    calib/stereo/stereo_motion_test.cc
    calib/stereo/stereo_analysis_test.cc
    calib/stereo/select_command_test.cc
    calib/stereo/stereo_fixtures.cc
  LIBRARIES roadcalib_sim_test_drives opencv_imgcodecs opencv_imgproc)
target_compile_definitions(stereo_tests PRIVATE ROADCALIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                ROADCALIB_EXECUTABLE="$<TARGET_FILE:roadcalib>")
add_dependencies(stereo_tests roadcalib)

# The calibration report (issue 7): its units, `roadcalib report`, and the page in headless chromium.
roadcalib_add_test_program(calibration_report_tests
  SOURCES
    report/verdict_test.cc
    report/calibration_json_read_test.cc
    report/calibration_report_test.cc
    report/calibration_report_browser_test.cc
    report/report_command_test.cc
    report/report_test_fixture.cc
    report/browser.cc
  LIBRARIES roadcalib_report roadcalib_sim_test_drives opencv_imgcodecs)
roadcalib_enable_offscreen_gl(calibration_report_tests)
target_compile_definitions(calibration_report_tests PRIVATE ROADCALIB_EXECUTABLE="$<TARGET_FILE:roadcalib>")
add_dependencies(calibration_report_tests roadcalib)

# The experiments workbench (issue 8): quick sizes as smoke tests, its helpers, the box plot and
# `roadcalib experiment`.
roadcalib_add_test_program(experiments_tests
  SOURCES
    experiments/experiments_test.cc
    experiments/experiment_outputs.cc
    experiments/output_test.cc
    experiments/merge_runs_test.cc
    experiments/box_plot_test.cc
    experiments/experiment_command_test.cc
    app/run_roadcalib.cc
  LIBRARIES roadcalib_experiments roadcalib_sim_test_drives opencv_imgcodecs)
roadcalib_enable_offscreen_gl(experiments_tests)
target_compile_definitions(experiments_tests PRIVATE ROADCALIB_EXECUTABLE="$<TARGET_FILE:roadcalib>")
add_dependencies(experiments_tests roadcalib)

# libFuzzer targets for the file parsers (ROADCALIB_FUZZ, scripts/sanitize.sh).
if(ROADCALIB_FUZZ)
  add_subdirectory(fuzz)
endif()
