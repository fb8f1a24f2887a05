#pragma once
/// @file axis_order.hpp
/// @brief Axis orders (XYZ, ZXZ, ...) and the two angle conventions of the lecture.

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace quatviz {

enum class Axis { X = 0, Y = 1, Z = 2 };

/// @brief Euler angles turn about the body's local axes, fixed angles about the global axes.
enum class AngleConvention { Euler, Fixed };

/// @brief Three axes, in the order the rotations are applied; no axis twice in a row.
/// Tait-Bryan orders use three different axes (XYZ), proper orders repeat the first (XYX).
class AxisOrder {
 public:
  /// Parses "XYZ" (case-insensitive); throws InvalidInput naming the problem.
  static AxisOrder parse(std::string_view text);
  /// All 12 orders: the 6 Tait-Bryan ones first, then the 6 proper ones.
  static const std::vector<AxisOrder>& all();

  constexpr AxisOrder(Axis first, Axis second, Axis third) : axes_{first, second, third} {}
  constexpr Axis operator[](int i) const { return axes_[static_cast<std::size_t>(i)]; }
  constexpr int index(int i) const { return static_cast<int>(axes_[static_cast<std::size_t>(i)]); }
  constexpr bool isProper() const { return axes_[0] == axes_[2]; }
  /// The same three axes in the opposite order.
  constexpr AxisOrder reversed() const { return AxisOrder(axes_[2], axes_[1], axes_[0]); }
  std::string name() const;
  constexpr bool operator==(const AxisOrder&) const = default;

 private:
  std::array<Axis, 3> axes_;
};

}  // namespace quatviz
