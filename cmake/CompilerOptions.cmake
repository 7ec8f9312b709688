include(Sanitizers)

# One place for the language standard and the warnings every roadcalib target gets.
function(roadcalib_target_options target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual)
  roadcalib_sanitizer_options(${target})
endfunction()

# A static library per module folder: roadcalib_add_library(NAME SOURCES ... ).
function(roadcalib_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  roadcalib_target_options(${name})
  roadcalib_fuzz_instrument(${name})
endfunction()
