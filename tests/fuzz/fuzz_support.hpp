#pragma once
// What every fuzz target checks besides "no crash": a property that must hold for accepted input.
#include <cstdio>
#include <cstdlib>

#define QUATVIZ_FUZZ_REQUIRE(condition)                                                   \
  do {                                                                                    \
    if (!(condition)) {                                                                   \
      std::fprintf(stderr, "property violated: %s (%s:%d)\n", #condition, __FILE__, __LINE__); \
      std::abort();                                                                       \
    }                                                                                     \
  } while (0)
