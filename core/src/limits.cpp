#include "quatviz/limits.hpp"

#include "quatviz/errors.hpp"

namespace quatviz {

void checkSteps(long long steps, const std::string& what) {
  if (steps < 1 || steps > kMaxSteps) {
    throw InvalidInput(what, "must be in [1, " + std::to_string(kMaxSteps) + "], got " + std::to_string(steps));
  }
}

}  // namespace quatviz
