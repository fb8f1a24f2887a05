# quatviz::viz -- core + VTK 9.1 (and cairo for vector figures): the views, offscreen rendering
# and figure export. No Qt.
add_library(quatviz_viz
  src/body_view.cpp
  src/circle_view.cpp
  src/rotate_view.cpp
  src/shape_view.cpp
  src/rbf_view.cpp
  src/curve_view.cpp
  src/figure.cpp
  src/gimbal_view.cpp
  src/layout.cpp
  src/paint.cpp
  src/plots.cpp
  src/render.cpp
  src/s3_view.cpp
  src/style.cpp
  src/vector_export.cpp
  src/view_support.cpp
  src/views.cpp
  src/vtk_figure.cpp)
add_library(quatviz::viz ALIAS quatviz_viz)
target_include_directories(quatviz_viz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(quatviz_viz PUBLIC quatviz::core ${QUATVIZ_VIZ_VTK} PRIVATE PkgConfig::Cairo X11::X11 OpenGL::GL)
quatviz_target_options(quatviz_viz)
vtk_module_autoinit(TARGETS quatviz_viz MODULES ${QUATVIZ_VIZ_VTK})
