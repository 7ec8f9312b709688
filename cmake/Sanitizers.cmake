# ROADCALIB_SANITIZE and ROADCALIB_FUZZ (both OFF by default): the flags roadcalib_target_options
# and roadcalib_add_library add to every roadcalib target (scripts/sanitize.sh builds with both).
#   ROADCALIB_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer, stopping at the first
#                       report, with frame pointers for whole stack traces.
#   ROADCALIB_FUZZ:     libFuzzer (clang only): libraries get coverage instrumentation
#                       (-fsanitize=fuzzer-no-link), executables link its runtime, and the fuzz
#                       targets of tests/fuzz are built.
if(ROADCALIB_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ROADCALIB_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

set(ROADCALIB_SANITIZER_FLAGS "")
if(ROADCALIB_SANITIZE)
  list(APPEND ROADCALIB_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
       -fno-omit-frame-pointer)
endif()

# Compile and link flags for one target: the sanitizers on everything, and libFuzzer's link
# flag on executables too, since they link the instrumented libraries.
function(roadcalib_sanitizer_options target)
  if(ROADCALIB_SANITIZER_FLAGS)
    target_compile_options(${target} PRIVATE ${ROADCALIB_SANITIZER_FLAGS})
    target_link_options(${target} PRIVATE ${ROADCALIB_SANITIZER_FLAGS})
  endif()
  if(ROADCALIB_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# Coverage instrumentation for a library whose code the fuzz targets reach.
function(roadcalib_fuzz_instrument target)
  if(ROADCALIB_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()
