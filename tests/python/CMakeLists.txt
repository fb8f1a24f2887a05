# The Python module's tests (pytest) and the notebook, run against the module in the build tree,
# under Xvfb when the views are built (PNG figures need a display; SVG and PDF do not).
set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "PYTHONDONTWRITEBYTECODE=1" "PYDEVD_DISABLE_FILE_VALIDATION=1")
if(QUATVIZ_BUILD_APP)
  list(APPEND python_env "QUATVIZ_CLI=$<TARGET_FILE:quatviz>")
endif()
set(launcher "")
if(QUATVIZ_BUILD_VIZ)
  find_program(XVFB_RUN xvfb-run REQUIRED)
  set(launcher ${XVFB_RUN} -a)
endif()
add_test(NAME python.pytest COMMAND ${launcher} ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python.notebook COMMAND ${launcher} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py
         ${PROJECT_SOURCE_DIR}/docs/notebooks/interpolation.ipynb ${CMAKE_CURRENT_BINARY_DIR}/interpolation-executed.ipynb)
set_tests_properties(python.pytest python.notebook PROPERTIES LABELS python ENVIRONMENT "${python_env}" TIMEOUT 600)
