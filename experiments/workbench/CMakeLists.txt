# roadcalib_experiments: the experiments workbench (issue 8), run by `roadcalib experiment NAME`.
# It uses every library (ARCHITECTURE: "experiments use all"); it draws through roadcalib_plots,
# so executables that link it call roadcalib_enable_offscreen_gl().
roadcalib_add_library(roadcalib_experiments SOURCES
  ablation.cc
  accuracy.cc
  basin.cc
  experiment.cc
  merge_runs.cc
  output.cc
  repeatability.cc
  run_table.cc
  sensitivity.cc
  stereo_consistency.cc
  scan_on_map.cc
  stereo_depth.cc
  travel_direction.cc
  verdict_rate.cc
  workbench.cc
)
target_link_libraries(roadcalib_experiments PUBLIC roadcalib_calib roadcalib_render roadcalib_sim
                      PRIVATE roadcalib_report roadcalib_plots fmt::fmt)
# The simulated drive's scene when the user gives no drive.
target_compile_definitions(roadcalib_experiments PRIVATE
  ROADCALIB_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
