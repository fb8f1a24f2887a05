// Inputs at and past the size limits take work in proportion to their size: counted where the
// library counts it, and each test runs under a ctest TIMEOUT (tests/CMakeLists.txt), which a
// run quadratic in the size would exceed many times over.
#include <gmock/gmock.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "quatviz/sampled_scene.hpp"

namespace quatviz {
namespace {

/// A scene of two keys with a curve through `points` points, sampled `samples` times.
std::string curveScene(std::size_t points, int samples) {
  std::string text = R"({"keys": [{"rotation": "quat:1,0,0,0"}, {"rotation": "quat:0,1,0,0"}], "curve": {"samples": )" +
                     std::to_string(samples) + R"(, "points": [)";
  for (std::size_t i = 0; i < points; ++i) {
    // A wavy helix: the speed changes within every segment.
    const double t = double(i);
    text += (i ? ",[" : "[") + std::to_string(std::cos(0.01 * t) * (1 + 0.1 * std::sin(0.37 * t))) + "," +
            std::to_string(std::sin(0.01 * t)) + "," + std::to_string(0.001 * t) + "]";
  }
  return text + "]}}";
}

TEST(BoundedWork, CurveOfTheMostPointsSamplesInWorkLinearInItsPoints) {
  const SampledScene sampled(parseScene(curveScene(kMaxCurvePoints, kMaxCurveSamples), "long-curve.json"));
  const CurveSampling& curve = sampled.curveSampling();
  ASSERT_EQ(curve.rows.size(), 4u);
  for (const auto& row : curve.rows) EXPECT_EQ(row.parameters.size(), std::size_t(kMaxCurveSamples));
  // The quadrature's table of G costs each segment under a hundred evaluations; every sample,
  // step length and point of G(u) then integrates over a piece or two. Integrating from the start
  // of the curve for each of them would cost ~1e7 evaluations each.
  const long long perSegment = 200, perQuery = 500;
  const long long queries = 6LL * kMaxCurveSamples + 201;
  EXPECT_LT(curve.evaluations, perSegment * static_cast<long long>(kMaxCurvePoints) + perQuery * queries + kMaxCurveTableIntervals);
  EXPECT_NEAR(curve.lengthByQuadrature.back(), curve.length, 1e-12 * curve.length);
}

TEST(BoundedWork, AnArrayOfHalfAMillionObjectsIsRefusedInOnePass) {
  // Each object is parsed once, whatever the array around it holds (a parser that looked at the
  // whole array at every object's end took 39 s here).
  std::string text = R"({"keys": [)";
  for (int i = 0; i < 500'000; ++i) text += i ? ",{}" : "{}";
  text += "]}";
  EXPECT_THAT([&] { parseScene(text, "many.json"); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("many.json: keys: at most 100000 keys, got 500000")));
  // A key twice in one of them is still found.
  text.insert(text.size() - 2, R"(,{"time": 1, "time": 2})");
  EXPECT_THAT([&] { parseScene(text, "many.json"); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("the key 'time' appears twice in one object")));
}

TEST(BoundedWork, AFifoWithoutAWriterIsRefusedNotWaitedOn) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("quatviz-fifo-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path fifo = dir / "scene.json", link = dir / "link.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::filesystem::create_symlink(fifo, link);
  for (const auto& path : {fifo, link}) {
    EXPECT_THAT([&] { (void)readSceneFile(path); },
                ::testing::ThrowsMessage<InvalidInput>(
                    ::testing::StrEq(path.string() + ": not a regular file (a device, FIFO or socket)")));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace quatviz
