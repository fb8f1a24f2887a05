# Benchmarks are programs, not tests: run them by hand (see README), never from ctest.
find_package(benchmark REQUIRED)
find_package(glm REQUIRED)  # benchmark-only: the glm::slerp baseline
add_executable(core_bench core_bench.cpp)
target_link_libraries(core_bench PRIVATE quatviz::core benchmark::benchmark glm::glm)
quatviz_target_options(core_bench)

if(QUATVIZ_BUILD_VIZ)
  # Baseline of scripts/bench-render.sh.
  add_executable(bare_sphere bare_sphere.cpp)
  target_link_libraries(bare_sphere PRIVATE ${QUATVIZ_VIZ_VTK})
  quatviz_target_options(bare_sphere)
  vtk_module_autoinit(TARGETS bare_sphere MODULES ${QUATVIZ_VIZ_VTK})
  # Baseline of the window's start-up in scripts/bench-gui.sh.
  add_executable(bare_window bare_window.cpp)
  target_link_libraries(bare_window PRIVATE ${QUATVIZ_VIZ_VTK})
  quatviz_target_options(bare_window)
  vtk_module_autoinit(TARGETS bare_window MODULES ${QUATVIZ_VIZ_VTK})
endif()

if(QUATVIZ_BUILD_GUI)
  # scripts/bench-gui.sh: responsiveness and start-up of the window.
  add_executable(gui_bench gui_bench.cpp)
  target_link_libraries(gui_bench PRIVATE quatviz_app Qt5::Test)
  quatviz_target_options(gui_bench)
  vtk_module_autoinit(TARGETS gui_bench MODULES ${QUATVIZ_VIZ_VTK} VTK::GUISupportQt)
  # Baseline of the window's frames in scripts/bench-gui.sh: its two native views, one sphere each.
  add_executable(bare_qt_window bare_qt_window.cpp)
  target_link_libraries(bare_qt_window PRIVATE ${QUATVIZ_VIZ_VTK} VTK::GUISupportQt Qt5::Widgets Qt5::Test)
  quatviz_target_options(bare_qt_window)
  vtk_module_autoinit(TARGETS bare_qt_window MODULES ${QUATVIZ_VIZ_VTK} VTK::GUISupportQt)
endif()
