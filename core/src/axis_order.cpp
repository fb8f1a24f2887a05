#include "quatviz/axis_order.hpp"
#include "quatviz/number_text.hpp"

#include <cctype>

#include "quatviz/constants.hpp"

namespace quatviz {

AxisOrder AxisOrder::parse(std::string_view text) {
  const std::string shown = quoted(text);
  if (text.size() != 3) {
    throw InvalidInput("axis order " + shown + " must be three letters from X, Y, Z");
  }
  std::array<Axis, 3> axes{};
  for (std::size_t i = 0; i < 3; ++i) {
    switch (std::toupper(static_cast<unsigned char>(text[i]))) {
      case 'X': axes[i] = Axis::X; break;
      case 'Y': axes[i] = Axis::Y; break;
      case 'Z': axes[i] = Axis::Z; break;
      default:
        throw InvalidInput("axis order " + shown + ": " + quoted(std::string(1, text[i])) + " is not X, Y or Z");
    }
  }
  if (axes[0] == axes[1] || axes[1] == axes[2]) {
    throw InvalidInput("axis order " + shown + " repeats an axis immediately (like XXY); use e.g. XYZ or XYX");
  }
  return AxisOrder(axes[0], axes[1], axes[2]);
}

const std::vector<AxisOrder>& AxisOrder::all() {
  static const std::vector<AxisOrder> orders = [] {
    std::vector<AxisOrder> result;
    for (const char* name : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"}) {
      result.push_back(parse(name));
    }
    return result;
  }();
  return orders;
}

std::string AxisOrder::name() const {
  std::string result;
  for (Axis a : axes_) result += "XYZ"[static_cast<int>(a)];
  return result;
}

}  // namespace quatviz
