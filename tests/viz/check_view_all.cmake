# `render --view all -o NAME.EXT` writes NAME-VIEW.EXT for every view of the scene, beside NAME,
# and makes no directory called NAME.EXT.
#   -DPROGRAM=quatviz -DOUT=dir
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${PROGRAM} render --view all -o ${OUT}/fig.svg RESULT_VARIABLE code OUTPUT_VARIABLE listed ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "render --view all failed (${code}): ${err}")
endif()
if(IS_DIRECTORY ${OUT}/fig.svg)
  message(FATAL_ERROR "render --view all made a directory fig.svg")
endif()
foreach(view s3 circle body gimbal plots)
  if(NOT EXISTS ${OUT}/fig-${view}.svg)
    message(FATAL_ERROR "no ${OUT}/fig-${view}.svg; it wrote:\n${listed}")
  endif()
endforeach()
