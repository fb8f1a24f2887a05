# `render --view all -o NAME.EXT` writes NAME-VIEW.EXT for exactly the views of the scene (its
# "views", by default s3, body and plots), beside NAME, and makes no directory called NAME.EXT.
#   -DPROGRAM=quatviz -DOUT=dir
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(scenes ${CMAKE_CURRENT_LIST_DIR}/../../data/scenes)

# The views a scene file lists, or the default ones.
function(views_of json out)
  string(JSON count ERROR_VARIABLE none LENGTH "${json}" views)
  if(none)
    set(${out} s3 body plots PARENT_SCOPE)
    return()
  endif()
  set(views "")
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    string(JSON v GET "${json}" views ${i})
    list(APPEND views ${v})
  endforeach()
  set(${out} ${views} PARENT_SCOPE)
endfunction()

# check(NAME VIEWS... [SCENE file]): `render [SCENE] --view all -o OUT/NAME/fig.svg` writes fig-VIEW.svg
# for each of VIEWS and nothing else.
function(check name)
  cmake_parse_arguments(ARG "" "SCENE" "VIEWS" ${ARGN})
  set(dir ${OUT}/${name})
  file(MAKE_DIRECTORY ${dir})
  set(args render)
  if(ARG_SCENE)
    list(APPEND args ${ARG_SCENE})
  endif()
  execute_process(COMMAND ${PROGRAM} ${args} --view all -o ${dir}/fig.svg RESULT_VARIABLE code OUTPUT_VARIABLE listed ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${name}: render --view all failed (${code}): ${err}")
  endif()
  if(IS_DIRECTORY ${dir}/fig.svg)
    message(FATAL_ERROR "${name}: render --view all made a directory fig.svg")
  endif()
  set(expected "")
  foreach(view ${ARG_VIEWS})
    list(APPEND expected fig-${view}.svg)
  endforeach()
  file(GLOB written RELATIVE ${dir} ${dir}/*)
  list(SORT expected)
  list(SORT written)
  if(NOT written STREQUAL expected)
    message(FATAL_ERROR "${name}: render --view all wrote [${written}], the scene's views are [${expected}]; it printed:\n${listed}")
  endif()
endfunction()

# The embedded default scene (data/scenes/default.json).
file(READ ${scenes}/default.json json)
views_of("${json}" views)
check(default VIEWS ${views})

# A lesson whose views are not the default ones, in its own order.
file(READ ${scenes}/lerp-vs-slerp.json json)
views_of("${json}" views)
check(lerp-vs-slerp VIEWS ${views} SCENE ${scenes}/lerp-vs-slerp.json)

# The same lesson without a "views" list: s3, body and plots.
string(JSON json ERROR_VARIABLE none REMOVE "${json}" views)
file(WRITE ${OUT}/no-views.json "${json}")
check(no-views VIEWS s3 body plots SCENE ${OUT}/no-views.json)
