// The body view: bodies that fill their cells, labelled rows and the poses each lesson needs.
#include <gmock/gmock.h>

#include <filesystem>

#include "lessons.hpp"
#include "quatviz/viz/layout.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {
namespace {}  // namespace
}  // namespace quatviz::viz
