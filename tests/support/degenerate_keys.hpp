#pragma once
// Key sets at the edge of what interpolation can do, which every front-end must open, draw and
// step through (or refuse with a reason), never hang on: equal keys, q and -q, a half turn, a
// step of a billionth of a degree.
#include <vector>

namespace quatviz::test {

struct KeySet {
  const char* name;
  std::vector<const char*> keys;
};

inline const std::vector<KeySet>& degenerateKeySets() {
  static const std::vector<KeySet> sets = {
      {"identity-twice", {"quat:1,0,0,0", "quat:1,0,0,0"}},
      {"one-key-twice", {"axis-angle:1,2,3,70", "axis-angle:1,2,3,70"}},
      {"identity-three-times", {"quat:1,0,0,0", "quat:1,0,0,0", "quat:1,0,0,0"}},
      {"half-turn", {"quat:1,0,0,0", "axis-angle:0,0,1,180"}},
      {"q-and-minus-q", {"quat:0.5,0.5,0.5,0.5", "quat:-0.5,-0.5,-0.5,-0.5"}},
      {"tiny-step", {"axis-angle:0,0,1,30", "axis-angle:0,0,1,30.000000001"}},
      {"half-turn-and-back", {"quat:1,0,0,0", "axis-angle:1,0,0,180", "quat:1,0,0,0"}},
  };
  return sets;
}

}  // namespace quatviz::test
