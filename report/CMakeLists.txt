# roadcalib_report: overlays of points on images, visual QA pages (later: VTK off-screen plots and
# the calibration report).
roadcalib_add_library(roadcalib_report SOURCES
  calibration_report.cc
  drive_figures.cc
  figure_file.cc
  html.cc
  alignment_text.cc
  overlay.cc
  qa_report.cc
  result_plots.cc
  self_check_section.cc
  single_file.cc
  transform_table.cc
)
target_link_libraries(roadcalib_report PUBLIC roadcalib_calib roadcalib_render opencv_core
                      PRIVATE opencv_imgproc opencv_imgcodecs roadcalib_plots OpenSSL::Crypto)

# The off-screen plots (VTK) are a target of their own, so that roadcalib_report does not pull VTK.
add_subdirectory(plots)

# roadcalib_enable_offscreen_gl(<executable>): makes an executable able to draw the plots of
# report/plots with no X server (notes/dependencies.md, "VTK into an OSMesa context"):
# - links roadcalib_plots;
# - puts libOSMesa first among the executable's shared libraries, before libOpenGL/libGL that VTK
#   (and PCL through VTK) bring, whatever else the executable links and in which order; the other
#   order gives GL_VERSION=(null) and black images;
# - exports the GL loader interposition of report/plots/gl_interpose.cc (glXGetProcAddressARB,
#   glXGetProcAddress, glewInit) so that libGLEW and VTK resolve to it;
# - runs vtk_module_autoinit on the executable.
# OffscreenContext checks all of this at start-up and throws with a message if it is missing.
function(roadcalib_enable_offscreen_gl target)
  target_link_libraries(${target} PRIVATE PkgConfig::OSMESA roadcalib_plots ${VTK_LIBRARIES}
                        ${CMAKE_DL_LIBS})
  # Link options come before the objects and the libraries on the link line: libOSMesa's
  # DT_NEEDED entry is then the first, ahead of libOpenGL pulled in by any earlier library.
  target_link_options(${target} BEFORE PRIVATE
    "LINKER:--push-state,--no-as-needed" ${OSMESA_LINK_LIBRARIES} "LINKER:--pop-state")
  target_link_options(${target} PRIVATE
    "LINKER:--export-dynamic-symbol=glXGetProcAddressARB"
    "LINKER:--export-dynamic-symbol=glXGetProcAddress"
    "LINKER:--export-dynamic-symbol=glewInit")
  vtk_module_autoinit(TARGETS ${target} MODULES ${VTK_LIBRARIES})
endfunction()
