# roadcalib_plots: the report's charts and 3D map views, drawn by VTK into an OSMesa context with no
# X server and written as PNG. VTK stays inside this target (PRIVATE): its headers expose only
# standard and Eigen types. Executables that plot call roadcalib_enable_offscreen_gl()
# (report/CMakeLists.txt), which also links this target.
roadcalib_add_library(roadcalib_plots SOURCES
  box_plot.cc
  gl_interpose.cc
  line_plot.cc
  map_view.cc
  offscreen_context.cc
  palette.cc
  vtk_support.cc
)
# Order matters (notes/dependencies.md): libOSMesa before VTK, which brings libOpenGL and libGLX.
# VTK::InteractionStyle (not among the project's VTK components) gives vtkContextView the default
# interactor style it asks for; without it VTK warns on every chart.
target_link_libraries(roadcalib_plots PUBLIC Eigen3::Eigen
                      PRIVATE PkgConfig::OSMESA ${VTK_LIBRARIES} VTK::InteractionStyle
                              ${CMAKE_DL_LIBS})
vtk_module_autoinit(TARGETS roadcalib_plots MODULES ${VTK_LIBRARIES} VTK::InteractionStyle)
