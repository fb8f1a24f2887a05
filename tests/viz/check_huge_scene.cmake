# A scene at the step limit (10^6 steps x 13 methods): the figures draw what a figure can show,
# so the SVG stays small, and the samples stream out in bounded memory. A watchdog (the test's
# TIMEOUT) catches a run that takes far longer than the seconds it takes.
#   -DPROGRAM=quatviz -DSCENE=million-steps.json -DOUT=dir
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${PROGRAM} render ${SCENE} --view s3 -o ${OUT}/s3.svg RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "render failed (${code}): ${err}")
endif()
file(SIZE ${OUT}/s3.svg size)
if(size GREATER 5000000)
  message(FATAL_ERROR "the S3 figure of a 10^6-step scene is ${size} bytes (over 5 MB)")
endif()
file(READ ${OUT}/s3.svg svg)
if(NOT svg MATCHES "4096 of the scene")
  message(FATAL_ERROR "the figure does not say it draws 4096 of the scene's steps")
endif()
# The samples, streamed: the CSV has every row (13 methods x 1 000 001 samples + the header).
execute_process(COMMAND ${PROGRAM} sample --scene ${SCENE} -o ${OUT}/samples.csv RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "sample failed (${code}): ${err}")
endif()
file(SIZE ${OUT}/samples.csv size)
if(size LESS 1000000000)
  message(FATAL_ERROR "samples.csv is only ${size} bytes")
endif()
file(REMOVE ${OUT}/samples.csv)
