# Runs PROGRAM with ARGS (a ;-list) and fails unless it exits with EXPECTED (and, if
# EXPECT_STDERR is given, prints exactly one line on stderr containing it).
execute_process(COMMAND ${PROGRAM} ${ARGS} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code STREQUAL EXPECTED)
  message(FATAL_ERROR "expected exit ${EXPECTED}, got ${code}\nstdout: ${out}\nstderr: ${err}")
endif()
if(DEFINED EXPECT_STDERR)
  string(FIND "${err}" "${EXPECT_STDERR}" at)
  string(REGEX MATCHALL "\n" newlines "${err}")
  list(LENGTH newlines lines)
  if(at EQUAL -1 OR NOT lines EQUAL 1)
    message(FATAL_ERROR "expected one line on stderr containing '${EXPECT_STDERR}', got:\n${err}")
  endif()
endif()
