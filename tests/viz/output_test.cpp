// The painters' output: PNG text inside the layout's boxes, vector size bounded by what is visible.
#include <gmock/gmock.h>

#include <filesystem>

#include "lessons.hpp"
#include "quatviz/viz/layout.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {
namespace {}  // namespace
}  // namespace quatviz::viz
