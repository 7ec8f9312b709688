# The `roadcalib` executable: the one place that depends on every library.
# The commit and the dependencies' versions for the report's provenance, as configured.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE ROADCALIB_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ROADCALIB_GIT_COMMIT)
  set(ROADCALIB_GIT_COMMIT "unknown (not built from a git checkout)")
endif()
set(ROADCALIB_DEPENDENCIES "Embree ${embree_VERSION}, VTK ${VTK_VERSION}, PCL ${PCL_VERSION}, \
OpenCV ${OpenCV_VERSION}, NLopt ${NLopt_VERSION}, Eigen ${Eigen3_VERSION}, TBB ${TBB_VERSION}, \
OSMesa ${OSMESA_VERSION}")
configure_file(roadcalib_version.h.in ${CMAKE_CURRENT_BINARY_DIR}/roadcalib_version.h @ONLY)
add_executable(roadcalib
  main.cc
  calibrate_command.cc
  drive_options.cc
  experiment_command.cc
  info_command.cc
  options_file.cc
  provenance.cc
  qa_command.cc
  report_command.cc
  select_command.cc
  simulate_command.cc
  terminal_progress.cc
  transform_text.cc
)
target_include_directories(roadcalib PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
roadcalib_target_options(roadcalib)
target_link_libraries(roadcalib PRIVATE roadcalib_experiments roadcalib_report roadcalib_sim roadcalib_calib CLI11::CLI11 fmt::fmt
                      opencv_imgcodecs)
# The report draws its charts and 3D view with VTK off-screen (report/plots).
roadcalib_enable_offscreen_gl(roadcalib)
set_target_properties(roadcalib PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
