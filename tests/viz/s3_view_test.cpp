// The S³ and projections views: each path drawn once, landmarks, framing.
#include <gmock/gmock.h>

#include <filesystem>

#include "lessons.hpp"
#include "quatviz/viz/layout.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {
namespace {}  // namespace
}  // namespace quatviz::viz
