// Shape keyframes: the blend reproduces each key at its time, the cubic blend is C1 through the
// keys, and bad shape keys are refused naming the field.
#include "quatviz/shape.hpp"

#include <gmock/gmock.h>

#include "quatviz/sampled_scene.hpp"
#include "test_support.hpp"

namespace quatviz {
namespace {

using ::testing::HasSubstr;

const char* kScene = R"({"keys": [{"rotation": "quat:1,0,0,0"}, {"rotation": "axis-angle:0,0,1,90"}],
  "shape": {"interpolation": "cubic", "keys": [{"time": 0, "span": 0.6}, {"time": 0.4, "span": 1.3, "sweep": 25}, {"time": 1, "fin": 1.8, "sweep": 50}]}})";

TEST(Shape, TheBlendReproducesEveryKeyAtItsTimeAndIsC1ForTheCubic) {
  const Scene scene = parseScene(kScene, "shape.json");
  ASSERT_TRUE(scene.shape);
  const auto& shape = *scene.shape;
  const SampledScene sampled(scene);
  const ShapeTrack<double>& blend = *sampled.shapeTrack();
  for (std::size_t k = 0; k < shape.times.size(); ++k) {
    EXPECT_LT((blend.value(shape.times[k]) - aircraftVertices(shape.shapes[k])).norm(), 1e-12) << k;
  }
  // One-sided difference quotients at the inner key agree as h -> 0 (C1); the linear blend's do not.
  const double t = shape.times[1];
  auto slopes = [&](const ShapeTrack<double>& track, double h) {
    using Shape = ShapeTrack<double>::Shape;
    const Shape after = track.value(t + h), here = track.value(t), before = track.value(t - h);
    return std::pair<Shape, Shape>{(after - here) / h, (here - before) / h};
  };
  const auto [right, left] = slopes(blend, 1e-6);
  EXPECT_LT((right - left).norm(), 1e-4 * std::max(1.0, right.norm()));
  ShapeTrack<double> linear = blend;
  linear.timing().setInterpolation(Interpolation::Linear);
  const auto [lr, ll] = slopes(linear, 1e-6);
  EXPECT_GT((lr - ll).norm(), 0.1);
  // Every vertex of the topology is blended: the vertex count never changes.
  EXPECT_EQ(blend.value(0.7).cols(), 48);
}

TEST(Shape, BadShapeKeysAreRefusedNamingTheField) {
  auto errorOf = [](const std::string& shape) {
    try {
      parseScene(R"({"keys": [{"rotation": "quat:1,0,0,0"}, {"rotation": "axis-angle:0,0,1,90"}], "shape": )" + shape + "}", "s.json");
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_THAT(errorOf(R"({"keys": [{"time": 0}, {"time": 1, "span": 9}]})"), HasSubstr("shape.keys[1]: aircraft shape: span 9 is outside [0.2, 3]"));
  EXPECT_THAT(errorOf(R"({"keys": [{"time": 0}, {"time": 0}]})"), HasSubstr("shape.keys[1].time: must be greater"));
  EXPECT_THAT(errorOf(R"({"keys": [{"time": 0}]})"), HasSubstr("shape.keys: expected an array of 2 to 1000 shape keys"));
  // Each shape key is a whole aircraft: their number is limited (300000 once ran out of memory).
  std::string many = R"({"keys": [)";
  for (int i = 0; i <= 1000; ++i) many += (i ? "," : "") + std::string(R"({"time": )") + std::to_string(i) + "}";
  EXPECT_THAT(errorOf(many + "]}"), HasSubstr("shape keys"));
  EXPECT_THAT(errorOf(many + "]}"), HasSubstr("1000"));
  EXPECT_THAT(errorOf(R"({"keys": [{"time": 0}, {"time": 1, "wings": 2}]})"), HasSubstr("shape.keys[1].wings: unknown key"));
  EXPECT_THAT(errorOf(R"({"keys": [{"time": 0}, {"time": 1}], "interpolation": "spline"})"), HasSubstr("shape.interpolation"));
}

}  // namespace
}  // namespace quatviz
