cmake_minimum_required(VERSION 3.22)
project(roadcalib VERSION 0.1.0 DESCRIPTION "Target-less stereo camera to LiDAR calibration from the road"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROADCALIB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ROADCALIB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ROADCALIB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROADCALIB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CompilerOptions)
include(Dependencies)

# Dependencies point one way: render <- calib <- report <- calib/app; experiments use all.
add_subdirectory(render)
add_subdirectory(calib)
add_subdirectory(render/sim)
add_subdirectory(report)
add_subdirectory(experiments/workbench)
add_subdirectory(calib/app)

if(ROADCALIB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROADCALIB_BUILD_BENCHMARKS)
  add_subdirectory(experiments/benchmarks)
endif()
