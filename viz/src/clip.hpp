#pragma once
// Clipping a segment to a box, shared by the layout (chart areas) and the S³ view (its frame).
#include <algorithm>
#include <optional>
#include <utility>

namespace quatviz::viz::detail {

/// Liang-Barsky: the parameters [t0, t1] of the part of the segment from (x0, y0) to (x1, y1)
/// inside the box [left, right] x [top, bottom], if any.
inline std::optional<std::pair<double, double>> clipSegment(double x0, double y0, double x1, double y1, double left, double top, double right,
                                                            double bottom) {
  const double dx = x1 - x0, dy = y1 - y0;
  double t0 = 0, t1 = 1;
  for (const auto& [p, q] : {std::pair{-dx, x0 - left}, {dx, right - x0}, {-dy, y0 - top}, {dy, bottom - y0}}) {
    if (p == 0) {
      if (q < 0) return std::nullopt;
      continue;
    }
    const double t = q / p;
    if (p < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return std::nullopt;
  }
  return std::pair{t0, t1};
}

}  // namespace quatviz::viz::detail
