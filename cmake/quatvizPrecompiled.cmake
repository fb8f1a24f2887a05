# Precompiled headers: Eigen, which every core header includes, parsed once per target instead of
# once per source file; the test programs add GoogleTest and GoogleMock. Only headers from outside
# the project, which never change: the precompiled header is built once, and a change to a quatviz
# header rebuilds no more than it would without one. Measured in README, "Build times".
option(QUATVIZ_PRECOMPILE_HEADERS "Precompile Eigen (and GoogleTest for the tests) in the targets that include core" ON)

# quatviz_precompile_headers(TARGET [HEADER...]): Eigen and the HEADERs, as <name>, precompiled for TARGET.
function(quatviz_precompile_headers target)
  if(QUATVIZ_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} PRIVATE <Eigen/Core> <Eigen/Geometry> ${ARGN})
  endif()
endfunction()
