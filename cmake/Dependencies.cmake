# Every dependency comes from a Debian 12 package (scripts/install_dependencies.sh) and is found
# here once, through its own CMake config; modules link the imported targets they need.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d video ximgproc)
find_package(PCL 1.13 REQUIRED COMPONENTS common io search kdtree features filters sample_consensus
             segmentation)
find_package(embree 3 REQUIRED CONFIG)
find_package(NLopt 2.7 REQUIRED CONFIG)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
             RenderingContext2D RenderingContextOpenGL2 RenderingFreeType ChartsCore ViewsContext2D
             IOImage)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(TBB REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of the inputs (provenance)
if(ROADCALIB_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
endif()
if(ROADCALIB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)
endif()
