# libFuzzer targets, one per file parser (ROADCALIB_FUZZ; tests/fuzz/README.md). Each fuzz_NAME
# is NAME_fuzzer.cc; its seed corpus, kept as regression inputs, is corpus/NAME, which ctest
# runs once through (fuzz_NAME.corpus). scripts/sanitize.sh also fuzzes each for a while.
add_library(roadcalib_fuzz_support STATIC fuzz_support.cc)
target_include_directories(roadcalib_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
roadcalib_target_options(roadcalib_fuzz_support)
target_link_libraries(roadcalib_fuzz_support PUBLIC roadcalib_calib)

function(roadcalib_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(fuzz_${name} ${name}_fuzzer.cc ${ARG_SOURCES})
  roadcalib_target_options(fuzz_${name})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE roadcalib_fuzz_support ${ARG_LIBRARIES})
  add_test(NAME fuzz_${name}.corpus
           COMMAND fuzz_${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
endfunction()

roadcalib_add_fuzzer(kitti_calib)
roadcalib_add_fuzzer(kitti_timestamp)
roadcalib_add_fuzzer(kitti_oxts LIBRARIES opencv_imgcodecs)
target_compile_definitions(fuzz_kitti_oxts PRIVATE
  ROADCALIB_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
roadcalib_add_fuzzer(velodyne_bin)
roadcalib_add_fuzzer(pcd)
roadcalib_add_fuzzer(extrinsic_file)
roadcalib_add_fuzzer(native_drive LIBRARIES opencv_imgcodecs)
# The options file is part of the roadcalib executable, not of a library.
roadcalib_add_fuzzer(options_yaml SOURCES ${PROJECT_SOURCE_DIR}/calib/app/options_file.cc
                     LIBRARIES yaml-cpp)
roadcalib_add_fuzzer(calibration_json)
