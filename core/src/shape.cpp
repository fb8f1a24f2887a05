#include "quatviz/shape.hpp"

#include <cmath>

#include "quatviz/number_text.hpp"

namespace quatviz {

namespace {

struct Box {
  Vector3<double> centre, half;
};

void addBox(Eigen::Matrix<double, 3, Eigen::Dynamic>& v, int& column, const Box& b) {
  for (int corner = 0; corner < 8; ++corner) {
    const Vector3<double> local(b.centre.x() + ((corner & 1) ? b.half.x() : -b.half.x()), b.centre.y() + ((corner & 2) ? b.half.y() : -b.half.y()),
                                b.centre.z() + ((corner & 4) ? b.half.z() : -b.half.z()));
    v.col(column++) = local;
  }
}

}  // namespace

Eigen::Matrix<double, 3, Eigen::Dynamic> aircraftVertices(const AircraftShape& s) {
  auto check = [](double value, double lo, double hi, const char* name, const char* range) {
    if (!(value >= lo && value <= hi)) throw InvalidInput(std::string("aircraft shape: ") + name + " " + formatNumber(value) + " is outside " + range);
  };
  check(s.span, 0.2, 3, "span", "[0.2, 3]");
  check(s.sweep, -60, 60, "sweep", "[-60, 60] degrees");
  check(s.fin, 0.2, 3, "fin", "[0.2, 3]");
  Eigen::Matrix<double, 3, Eigen::Dynamic> v(3, 48);
  int c = 0;
  // Sweep: the wing's points move back (−x) in proportion to their distance from the body.
  const double k = std::tan(s.sweep * M_PI / 180);
  auto swept = [&](const Box& b) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> local(3, 8);
    int i = 0;
    addBox(local, i, b);
    for (int j = 0; j < 8; ++j) {
      Vector3<double> p = local.col(j);
      p.x() -= k * std::abs(p.y());
      v.col(c++) = p;
    }
  };
  addBox(v, c, {{-0.05, 0, 0}, {0.85, 0.13, 0.13}});          // fuselage
  swept({{0.1, 0, 0}, {0.24, 0.95 * s.span, 0.03}});          // wings
  addBox(v, c, {{-0.8, 0, 0}, {0.12, 0.38, 0.025}});          // tailplane
  addBox(v, c, {{0.95, 0, 0}, {0.15, 0.08, 0.08}});           // nose
  addBox(v, c, {{-0.8, 0, 0.02 + 0.26 * s.fin}, {0.13, 0.025, 0.26 * s.fin}});  // fin, on top
  swept({{0.1, 0.85 * s.span, 0.01}, {0.2, 0.12, 0.035}});    // left wing tip
  return v;
}

const std::vector<std::array<int, 3>>& aircraftTriangles() {
  static const std::vector<std::array<int, 3>> triangles = [] {
    std::vector<std::array<int, 3>> t;
    static constexpr int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (int box = 0; box < 6; ++box) {
      for (const auto& f : faces) {
        t.push_back({8 * box + f[0], 8 * box + f[1], 8 * box + f[2]});
        t.push_back({8 * box + f[0], 8 * box + f[2], 8 * box + f[3]});
      }
    }
    return t;
  }();
  return triangles;
}

}  // namespace quatviz
