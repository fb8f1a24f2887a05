# The quatviz executable. The command-line part (cli/) is Qt-free.
set(QUATVIZ_DEFAULT_SCENE ${PROJECT_SOURCE_DIR}/data/scenes/default.json)
file(READ ${QUATVIZ_DEFAULT_SCENE} QUATVIZ_DEFAULT_SCENE_JSON)
configure_file(cli/default_scene.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_scene.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${QUATVIZ_DEFAULT_SCENE})

add_library(quatviz_cli STATIC cli/cli.cpp)
target_include_directories(quatviz_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(quatviz_cli PUBLIC quatviz::core PRIVATE nlohmann_json::nlohmann_json)
quatviz_target_options(quatviz_cli)

add_executable(quatviz main.cpp)
target_link_libraries(quatviz PRIVATE quatviz_cli)
quatviz_target_options(quatviz)
install(TARGETS quatviz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
