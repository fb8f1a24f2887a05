#include <iostream>
#include <quatviz/interpolation.hpp>
#include <quatviz/rotation_text.hpp>

int main() {
  const auto a = quatviz::parseRotation("axis-angle:0,0,1,0").key;
  const auto b = quatviz::parseRotation("axis-angle:0,0,1,90").key;
  const auto mid = quatviz::makePath(quatviz::Method::parse("slerp"), a, b)->value(0.5);
  const bool ok = std::abs(quatviz::rotationAngle(mid).degrees() - 45.0) < 1e-12;
  std::cout << (ok ? "slerp ok" : "slerp wrong") << '\n';
  return ok ? 0 : 1;
}
