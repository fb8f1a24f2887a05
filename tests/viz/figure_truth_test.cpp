// Captions and numbers true to what the figure draws; colours that read in both themes.
#include <gmock/gmock.h>

#include <filesystem>

#include "lessons.hpp"
#include "quatviz/viz/layout.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {
namespace {}  // namespace
}  // namespace quatviz::viz
