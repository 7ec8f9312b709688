# roadcalib_report: overlays of points on images, visual QA pages (later: VTK off-screen plots and
# the calibration report).
roadcalib_add_library(roadcalib_report SOURCES
  html.cc
  overlay.cc
  qa_report.cc
)
target_link_libraries(roadcalib_report PUBLIC roadcalib_calib roadcalib_render opencv_core
                      PRIVATE opencv_imgproc opencv_imgcodecs)
