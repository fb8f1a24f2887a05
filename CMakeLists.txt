cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK 9.1 config needs MPI::MPI_C (see the viz block below).
project(quatviz VERSION 0.1.0 DESCRIPTION "See how orientations are interpolated" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUATVIZ_BUILD_TESTS "Build the test suite" ON)
option(QUATVIZ_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(QUATVIZ_BUILD_VIZ "Build the VTK views and quatviz render (needs VTK 9.1, cairo, X11)" ON)
option(QUATVIZ_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(QUATVIZ_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUATVIZ_BUILD_APP "Build the quatviz executable" ON)
option(QUATVIZ_BUILD_GUI "Build the Qt window (needs Qt5 and VTK's Qt support; with QUATVIZ_BUILD_VIZ)" ON)
option(QUATVIZ_BUILD_FUZZERS "Build the libFuzzer targets (clang; see the fuzz preset)" OFF)
option(QUATVIZ_BUILD_PYTHON "Build the Python module (needs pybind11, Python 3 and numpy)" ON)

include(GNUInstallDirs)
include(cmake/quatvizWarnings.cmake)
include(cmake/quatvizPrecompiled.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

if(NOT (QUATVIZ_BUILD_VIZ AND QUATVIZ_BUILD_APP))
  set(QUATVIZ_BUILD_GUI OFF)
endif()
if(QUATVIZ_BUILD_VIZ)
  # Debian's VTK 9.1 config refers to MPI::MPI_C, which exists only if MPI's C component was
  # found first; always name the VTK components, all in one call (a second call would replace
  # VTK_LIBRARIES).
  # The modules the code includes and links: data objects, the renderer and its OpenGL backend,
  # the trackball style, the sphere source, PNG reading and writing, the image difference of the
  # regression tests, and the Ogg/Theora movie writer. Text and charts are drawn by cairo, not VTK.
  set(quatviz_vtk_components CommonCore CommonDataModel RenderingCore RenderingOpenGL2 InteractionStyle
      FiltersSources IOImage ImagingCore IOOggTheora)
  # The VTK modules of the viz layer (no Qt in them); the window adds GUISupportQt.
  list(TRANSFORM quatviz_vtk_components PREPEND VTK:: OUTPUT_VARIABLE QUATVIZ_VIZ_VTK)
  if(QUATVIZ_BUILD_GUI)
    list(APPEND quatviz_vtk_components GUISupportQt)
    find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Test)
  endif()
  find_package(MPI COMPONENTS C)
  find_package(VTK 9.1 REQUIRED COMPONENTS ${quatviz_vtk_components})
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(Cairo REQUIRED IMPORTED_TARGET cairo cairo-svg cairo-pdf)
  find_package(X11 REQUIRED)
  # The page layer uploads the rows that changed itself (glTexSubImage2D).
  find_package(OpenGL REQUIRED)
endif()

if(QUATVIZ_BUILD_PYTHON)
  # The static libraries are linked into the Python module, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
add_subdirectory(core)
if(QUATVIZ_BUILD_VIZ)
  add_subdirectory(viz)
endif()
if(QUATVIZ_BUILD_PYTHON)
  # Debian's interpreter, the one whose numpy and scipy apt installs, unless told otherwise.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  add_subdirectory(python)
endif()
if(QUATVIZ_BUILD_APP)
  add_subdirectory(gui)
endif()

if(QUATVIZ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QUATVIZ_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# Install the core library as a CMake package: find_package(quatviz) and link quatviz::core.
include(CMakePackageConfigHelpers)
install(EXPORT quatvizTargets NAMESPACE quatviz:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quatviz)
configure_package_config_file(cmake/quatvizConfig.cmake.in ${PROJECT_BINARY_DIR}/quatvizConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quatviz)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/quatvizConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/quatvizConfig.cmake ${PROJECT_BINARY_DIR}/quatvizConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quatviz)
install(DIRECTORY data/scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/quatviz)
