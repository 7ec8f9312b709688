# Google Benchmark programs: they measure and report, they never pass or fail.
add_executable(io_benchmark io_benchmark.cc)
roadcalib_target_options(io_benchmark)
target_compile_definitions(io_benchmark PRIVATE
  ROADCALIB_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
target_link_libraries(io_benchmark PRIVATE roadcalib_calib benchmark::benchmark)

add_executable(render_benchmark render_benchmark.cc)
roadcalib_target_options(render_benchmark)
target_link_libraries(render_benchmark PRIVATE roadcalib_render roadcalib_synthetic_map
                      benchmark::benchmark)

add_executable(map_benchmark map_benchmark.cc)
roadcalib_target_options(map_benchmark)
target_compile_definitions(map_benchmark PRIVATE
  ROADCALIB_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
target_link_libraries(map_benchmark PRIVATE roadcalib_calib benchmark::benchmark)

add_executable(select_benchmark select_benchmark.cc)
roadcalib_target_options(select_benchmark)
target_compile_definitions(select_benchmark PRIVATE ROADCALIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(select_benchmark PRIVATE roadcalib_calib roadcalib_sim benchmark::benchmark)

add_executable(calibration_benchmark calibration_benchmark.cc)
roadcalib_target_options(calibration_benchmark)
target_compile_definitions(calibration_benchmark PRIVATE
  ROADCALIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ROADCALIB_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(calibration_benchmark PRIVATE roadcalib_calib roadcalib_sim benchmark::benchmark)
