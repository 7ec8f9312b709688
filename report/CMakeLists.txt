# roadcalib_report: overlays of points on images (later: VTK off-screen plots and the HTML report).
roadcalib_add_library(roadcalib_report SOURCES
  overlay.cc
)
target_link_libraries(roadcalib_report PUBLIC roadcalib_render opencv_core PRIVATE opencv_imgproc)
