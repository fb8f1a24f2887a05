// The plots and curve views: each lesson's charts answer its question.
#include <gmock/gmock.h>

#include <filesystem>

#include "lessons.hpp"
#include "quatviz/viz/layout.hpp"
#include "quatviz/viz/views.hpp"

namespace quatviz::viz {
namespace {}  // namespace
}  // namespace quatviz::viz
