# Google Benchmark programs: they measure and report, they never pass or fail.
# roadcalib_add_benchmark(NAME LIBRARIES ...): NAME.cc, with the paths benchmarks read data from.
function(roadcalib_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "LIBRARIES" ${ARGN})
  add_executable(${name} ${name}.cc)
  roadcalib_target_options(${name})
  target_compile_definitions(${name} PRIVATE
    ROADCALIB_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
    ROADCALIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ROADCALIB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} benchmark::benchmark)
endfunction()

roadcalib_add_benchmark(io_benchmark LIBRARIES roadcalib_calib)
roadcalib_add_benchmark(render_benchmark LIBRARIES roadcalib_render roadcalib_synthetic_map)
roadcalib_add_benchmark(map_benchmark LIBRARIES roadcalib_calib)
roadcalib_add_benchmark(select_benchmark LIBRARIES roadcalib_calib roadcalib_sim)
roadcalib_add_benchmark(calibration_benchmark LIBRARIES roadcalib_calib roadcalib_sim)
