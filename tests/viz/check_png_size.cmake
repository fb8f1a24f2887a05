# Renders a PNG larger than the X screen and checks its size from the PNG header (IHDR).
#   -DPROGRAM=quatviz -DOUT=file.png -DWIDTH=w -DHEIGHT=h -DARGS=extra;render;args
execute_process(COMMAND ${PROGRAM} render ${ARGS} -o ${OUT} RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "render failed (${code}): ${err}")
endif()
file(READ ${OUT} header LIMIT 24 HEX)
string(SUBSTRING "${header}" 32 8 w)
string(SUBSTRING "${header}" 40 8 h)
math(EXPR w "0x${w}")
math(EXPR h "0x${h}")
if(NOT w EQUAL WIDTH OR NOT h EQUAL HEIGHT)
  message(FATAL_ERROR "${OUT} is ${w}x${h}, expected ${WIDTH}x${HEIGHT}")
endif()
