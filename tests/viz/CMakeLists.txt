# viz tests: the figures' geometry against core's numbers and the vector output (no display
# needed), and the regression images of every lesson scene in each of its views (under Xvfb).
quatviz_gtest(viz_tests LABEL viz
  SOURCES figure_test.cpp layout_test.cpp vector_test.cpp body_view_test.cpp lesson_charts_test.cpp s3_view_test.cpp
          output_test.cpp figure_truth_test.cpp
  LIBS quatviz::viz)
vtk_module_autoinit(TARGETS viz_tests MODULES ${QUATVIZ_VIZ_VTK})
quatviz_precompile_headers(viz_tests <gtest/gtest.h> <gmock/gmock.h>)
# The vector tests read the SVG as XML (libxml2) and the PDF back through poppler's tools.
find_package(LibXml2 REQUIRED)
find_program(PDFTOTEXT pdftotext REQUIRED)
find_program(PDFTOCAIRO pdftocairo REQUIRED)
target_link_libraries(viz_tests PRIVATE LibXml2::LibXml2)
target_compile_definitions(viz_tests PRIVATE QUATVIZ_PDFTOTEXT="${PDFTOTEXT}" QUATVIZ_PDFTOCAIRO="${PDFTOCAIRO}")

add_executable(render_check render_check.cpp)
target_link_libraries(render_check PRIVATE quatviz::viz)
quatviz_target_options(render_check)
vtk_module_autoinit(TARGETS render_check MODULES ${QUATVIZ_VIZ_VTK})

# Rendering needs an X server: each image test starts its own Xvfb (Mesa's software renderer).
# xvfb-run -a alone races when tests run in parallel (two servers pick the same free number), so
# every test starts its search at a display number of its own.
find_program(XVFB_RUN xvfb-run REQUIRED)
set_property(GLOBAL PROPERTY quatviz_next_display 200)
function(quatviz_xvfb_command out)
  get_property(n GLOBAL PROPERTY quatviz_next_display)
  math(EXPR next "${n} + 1")
  set_property(GLOBAL PROPERTY quatviz_next_display ${next})
  set(${out} ${XVFB_RUN} -a -n ${n} PARENT_SCOPE)
endfunction()
set(QUATVIZ_BASELINE_DIR ${PROJECT_SOURCE_DIR}/data/baselines)
set(QUATVIZ_RENDER_OUT ${CMAKE_CURRENT_BINARY_DIR}/render-out)

# quatviz_add_render_test(SCENE_FILE VIEW): compare the view with data/baselines/SCENE-VIEW.png.
function(quatviz_add_render_test scene_file view)
  get_filename_component(stem ${scene_file} NAME_WE)
  set(name render.${stem}.${view})
  quatviz_xvfb_command(xvfb)
  add_test(NAME ${name} COMMAND ${xvfb} $<TARGET_FILE:render_check> ${scene_file} ${view}
           ${QUATVIZ_BASELINE_DIR}/${stem}-${view}.png ${QUATVIZ_RENDER_OUT})
  set_tests_properties(${name} PROPERTIES LABELS render TIMEOUT 120)
endfunction()

# Every lesson scene in each view it lists.
file(GLOB lesson_scenes ${PROJECT_SOURCE_DIR}/data/scenes/*.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${lesson_scenes})
foreach(scene_file ${lesson_scenes})
  file(READ ${scene_file} scene_json)
  string(JSON view_count ERROR_VARIABLE no_views LENGTH "${scene_json}" views)
  if(no_views)
    set(views s3 body plots)
  else()
    set(views "")
    math(EXPR last "${view_count} - 1")
    foreach(i RANGE ${last})
      string(JSON v GET "${scene_json}" views ${i})
      list(APPEND views ${v})
    endforeach()
  endif()
  foreach(view ${views})
    quatviz_add_render_test(${scene_file} ${view})
  endforeach()
endforeach()

# The comparison is strict enough: identical renders give 0 and a 1 degree turn of a key fails.
foreach(case "default;s3" "default;body" "matrix-collapse;body" "gimbal-lock;gimbal")
  list(GET case 0 stem)
  list(GET case 1 view)
  quatviz_xvfb_command(xvfb)
  add_test(NAME render.sensitivity.${stem}.${view}
           COMMAND ${xvfb} $<TARGET_FILE:render_check> ${PROJECT_SOURCE_DIR}/data/scenes/${stem}.json ${view} -
                   ${QUATVIZ_RENDER_OUT} --sensitivity)
  set_tests_properties(render.sensitivity.${stem}.${view} PROPERTIES LABELS render TIMEOUT 120)
endforeach()

# The CLI without a display: a one-line error and exit code 4 (the machine lacks a display), not VTK's abort.
add_test(NAME render.no_display COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CMAKE_COMMAND} -DEXPECTED=4
         -DPROGRAM=$<TARGET_FILE:quatviz> "-DARGS=render;-o;${QUATVIZ_RENDER_OUT}/none.png" -DEXPECT_STDERR=xvfb-run
         -P ${PROJECT_SOURCE_DIR}/tests/gui/expect_exit.cmake)
set_tests_properties(render.no_display PROPERTIES LABELS render)

# Vector output through the CLI, checked with xmllint and poppler's tools.
foreach(case "default;s3;Lerp, slerp and friends" "matrix-collapse;body;Interpolating rotation matrices"
             "gimbal-lock;gimbal;Fixed angles and gimbal lock" "ease-in-out;plots;Ease-in and ease-out"
             "arc-length;curve;Arc length")
  list(GET case 0 stem)
  list(GET case 1 view)
  list(GET case 2 title)
  quatviz_xvfb_command(xvfb)
  add_test(NAME vector.${stem}.${view}
           COMMAND ${xvfb} ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:quatviz> -DSCENE=${PROJECT_SOURCE_DIR}/data/scenes/${stem}.json
                   -DVIEW=${view} -DOUT=${QUATVIZ_RENDER_OUT}/vector "-DTITLE=${title}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_vector.cmake)
  set_tests_properties(vector.${stem}.${view} PROPERTIES LABELS render TIMEOUT 120)
endforeach()

# SVG and PDF need no X server at all.
add_test(NAME render.vector_without_display COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CMAKE_COMMAND} -DEXPECTED=0
         -DPROGRAM=$<TARGET_FILE:quatviz> "-DARGS=render;--view;body;-o;${QUATVIZ_RENDER_OUT}/no-display.pdf"
         -P ${PROJECT_SOURCE_DIR}/tests/gui/expect_exit.cmake)
set_tests_properties(render.vector_without_display PROPERTIES LABELS render)

# --view all with a file name: NAME-VIEW.EXT beside it.
add_test(NAME render.view_all_beside_a_file_name COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:quatviz> -DOUT=${QUATVIZ_RENDER_OUT}/view-all
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_view_all.cmake)
set_tests_properties(render.view_all_beside_a_file_name PROPERTIES LABELS render)

# Bad render requests: exit 2 with a one-line reason, nothing written.
function(quatviz_render_refuses name expect)
  add_test(NAME render.refuses.${name} COMMAND ${CMAKE_COMMAND} -DEXPECTED=2 -DPROGRAM=$<TARGET_FILE:quatviz>
           "-DARGS=render;${ARGN}" -DEXPECT_STDERR=${expect} -P ${PROJECT_SOURCE_DIR}/tests/gui/expect_exit.cmake)
  set_tests_properties(render.refuses.${name} PROPERTIES LABELS render)
endfunction()
quatviz_render_refuses(format "unknown figure format" -o ${QUATVIZ_RENDER_OUT}/x.gif)
quatviz_render_refuses(size "--size" --size 10x10 -o ${QUATVIZ_RENDER_OUT}/x.svg)
quatviz_render_refuses(scale "--scale" --scale 0 -o ${QUATVIZ_RENDER_OUT}/x.svg)
quatviz_render_refuses(tiny_scale "at least 64 pixels a side" --scale 0.001 -o ${QUATVIZ_RENDER_OUT}/x.png)
quatviz_render_refuses(theme "--theme" --theme sepia -o ${QUATVIZ_RENDER_OUT}/x.svg)
quatviz_render_refuses(view "unknown view" --view globe -o ${QUATVIZ_RENDER_OUT}/x.svg)
quatviz_render_refuses(curve_view "needs a" --view curve -o ${QUATVIZ_RENDER_OUT}/x.svg)
quatviz_render_refuses(time "--t" --t nan -o ${QUATVIZ_RENDER_OUT}/x.svg)
quatviz_render_refuses(missing_scene "cannot open" ${QUATVIZ_RENDER_OUT}/none.json -o ${QUATVIZ_RENDER_OUT}/x.svg)
quatviz_render_refuses(unwritable "cannot write" -o /nonexistent-dir/x.svg)
# An output that is a symlink loop: refused naming it (once an internal error).
file(MAKE_DIRECTORY ${QUATVIZ_RENDER_OUT})
file(CREATE_LINK loop-b.svg ${QUATVIZ_RENDER_OUT}/loop-a.svg SYMBOLIC)
file(CREATE_LINK loop-a.svg ${QUATVIZ_RENDER_OUT}/loop-b.svg SYMBOLIC)
quatviz_render_refuses(symlink_loop "symbolic links" -o ${QUATVIZ_RENDER_OUT}/loop-a.svg)
# Two scenes of one name into one folder: refused before either is written, not one overwriting the other.
quatviz_render_refuses(same_name "would both be written" ${PROJECT_SOURCE_DIR}/data/scenes/default.json
                       ${PROJECT_SOURCE_DIR}/data/scenes/../scenes/default.json -o ${QUATVIZ_RENDER_OUT}/same-name/ --format svg)

# A PNG larger than the virtual screen (1280x1024): offscreen framebuffer, exact size.
quatviz_xvfb_command(xvfb)
add_test(NAME render.large_png COMMAND ${xvfb} ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:quatviz>
         -DOUT=${QUATVIZ_RENDER_OUT}/large.png -DWIDTH=4200 -DHEIGHT=3000 "-DARGS=--view;body;--size;2100x1500;--scale;2"
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_png_size.cmake)
set_tests_properties(render.large_png PROPERTIES LABELS render TIMEOUT 180)
quatviz_render_refuses(highlight_unknown "--highlight" --highlight frobnicate -o ${QUATVIZ_RENDER_OUT}/x.svg)
quatviz_render_refuses(highlight_not_compared "does not compare squad" --highlight squad -o ${QUATVIZ_RENDER_OUT}/x.svg)

# Curves of any finite size are measured in bounded work (they once took minutes): the curve and
# plots views of each finish well inside the watchdog; a length past the largest double is refused.
foreach(stem large-curve huge-curve tiny-curve)
  quatviz_xvfb_command(xvfb)
  add_test(NAME render.bounded.${stem} COMMAND ${xvfb} $<TARGET_FILE:quatviz> render ${PROJECT_SOURCE_DIR}/tests/data/${stem}.json
           --view all -o ${QUATVIZ_RENDER_OUT}/bounded-${stem}/)
  set_tests_properties(render.bounded.${stem} PROPERTIES LABELS render TIMEOUT 60)
endforeach()
quatviz_render_refuses(overflowing_curve "overflowing-curve.json: the curve view: curve: too large to measure"
                       ${PROJECT_SOURCE_DIR}/tests/data/overflowing-curve.json --view all -o ${QUATVIZ_RENDER_OUT}/overflow.svg)

# A scene at the step limit: a small figure and every sample, in bounded time and memory.
add_test(NAME render.bounded.million_steps COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:quatviz>
         -DSCENE=${PROJECT_SOURCE_DIR}/tests/data/million-steps.json -DOUT=${QUATVIZ_RENDER_OUT}/million
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_huge_scene.cmake)
set_tests_properties(render.bounded.million_steps PROPERTIES LABELS render TIMEOUT 300)
quatviz_render_refuses(empty_view "option --view needs a value" --view= -o ${QUATVIZ_RENDER_OUT}/x.svg)
# A figure name that is a link to a device: refused, the device untouched.
file(MAKE_DIRECTORY ${QUATVIZ_RENDER_OUT})
file(CREATE_LINK /dev/null ${QUATVIZ_RENDER_OUT}/device.svg SYMBOLIC)
quatviz_render_refuses(device_output "it is a character device" --view s3 -o ${QUATVIZ_RENDER_OUT}/device.svg)

# Bounded time: every lesson, and every degenerate key set (equal keys, identity keys, q and -q, a
# half turn, a tiny step), in every view, projection, page size and theme, as PNG, SVG and PDF;
# each figure under a watchdog, each test under a time limit: a test that fails on a hang.
add_executable(bounded_figures bounded_figures.cpp)
target_link_libraries(bounded_figures PRIVATE quatviz::viz nlohmann_json::nlohmann_json)
target_compile_definitions(bounded_figures PRIVATE QUATVIZ_LESSON_DIR="${PROJECT_SOURCE_DIR}/data/scenes")
quatviz_target_options(bounded_figures)
vtk_module_autoinit(TARGETS bounded_figures MODULES ${QUATVIZ_VIZ_VTK})
foreach(scene_file ${lesson_scenes})
  get_filename_component(stem ${scene_file} NAME_WE)
  quatviz_xvfb_command(xvfb)
  add_test(NAME bounded.lesson.${stem} COMMAND ${xvfb} $<TARGET_FILE:bounded_figures> lesson ${scene_file} ${QUATVIZ_RENDER_OUT}/bounded-${stem})
  set_tests_properties(bounded.lesson.${stem} PROPERTIES LABELS bounded TIMEOUT 300)
endforeach()
quatviz_xvfb_command(xvfb)
add_test(NAME bounded.stress COMMAND ${xvfb} $<TARGET_FILE:bounded_figures> stress ${QUATVIZ_RENDER_OUT}/bounded-stress)
set_tests_properties(bounded.stress PROPERTIES LABELS bounded TIMEOUT 600)
foreach(keys identity-twice one-key-twice identity-three-times half-turn q-and-minus-q tiny-step half-turn-and-back)
  quatviz_xvfb_command(xvfb)
  add_test(NAME bounded.keys.${keys} COMMAND ${xvfb} $<TARGET_FILE:bounded_figures> degenerate ${keys} ${QUATVIZ_RENDER_OUT}/bounded-${keys})
  set_tests_properties(bounded.keys.${keys} PROPERTIES LABELS bounded TIMEOUT 600)
endforeach()

# PNG text where the layout measured it: every lesson in each of its views at 600x450, 640x480
# and 1024x768, the pixels its texts change inside the texts' boxes (viz_tests' PngText, under Xvfb).
foreach(scene_file ${lesson_scenes})
  get_filename_component(stem ${scene_file} NAME_WE)
  string(REPLACE "-" "_" case ${stem})
  quatviz_xvfb_command(xvfb)
  add_test(NAME output.png_text.${stem} COMMAND ${xvfb} -s "-screen 0 1280x1024x24" $<TARGET_FILE:viz_tests>
           --gtest_filter=Lessons/PngText.PixelsInsideTheLayoutsBoxes/${case})
  set_tests_properties(output.png_text.${stem} PROPERTIES LABELS render TIMEOUT 300)
endforeach()

quatviz_xvfb_command(xvfb)
add_test(NAME output.png_text_4k COMMAND ${xvfb} -s "-screen 0 1280x1024x24" $<TARGET_FILE:viz_tests> --gtest_filter=PngText.A4kPageDrawsItsTextNotBlocks)
set_tests_properties(output.png_text_4k PROPERTIES LABELS render TIMEOUT 300)

# Every lesson's every view as SVG and PDF at a slide's and a 4K screen's size: at most 1 MB each.
foreach(size 1024x768 3840x2160)
  add_test(NAME vector.size.${size} COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:quatviz> -DSCENES=${PROJECT_SOURCE_DIR}/data/scenes
           -DOUT=${QUATVIZ_RENDER_OUT}/vector-size-${size} -DSIZE=${size} -DLIMIT=1000000
           -P ${CMAKE_CURRENT_SOURCE_DIR}/check_vector_size.cmake)
  set_tests_properties(vector.size.${size} PROPERTIES LABELS vector TIMEOUT 300)
endforeach()
