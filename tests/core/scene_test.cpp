// Scene files: the lesson scenes load, bad files are refused with the JSON path of the problem,
// and sampling a scene walks its keys continuously.
#include "quatviz/scene.hpp"

#include <gmock/gmock.h>

#include <fstream>

#include "test_support.hpp"

namespace quatviz {
namespace {

using ::testing::HasSubstr;

std::string errorOf(const std::string& json) {
  try {
    parseScene(json, "lesson.json");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(accepted)";
}

const char* kTwoKeys = R"({"keys": [{"rotation": "axis-angle:0,0,1,0"}, {"rotation": "axis-angle:0,0,1,90"}]})";

TEST(Scene, EveryLessonSceneLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(QUATVIZ_SCENE_DIR)) {
    if (entry.path().extension() != ".json") continue;
    const Scene scene = loadScene(entry.path());
    EXPECT_GE(scene.keys.size(), 2u) << entry.path();
    EXPECT_FALSE(scene.name.empty()) << entry.path();
    for (const Method& m : scene.methods) EXPECT_EQ(sampleScene(scene, m).size(), std::size_t(scene.steps) + 1);
    ++count;
  }
  EXPECT_GE(count, 1);
}

TEST(Scene, DefaultsAndEvenlySpreadTimes) {
  const Scene scene = parseScene(R"({"keys": [{"rotation": "quat:1,0,0,0"}, {"rotation": "quat:0,1,0,0"},
                                              {"rotation": "quat:0,0,1,0"}]})", "x");
  ASSERT_EQ(scene.keys.size(), 3u);
  EXPECT_DOUBLE_EQ(scene.keys[1].time, 0.5);
  EXPECT_EQ(scene.steps, 64);
  EXPECT_EQ(scene.methods.size(), 1u);
  EXPECT_EQ(scene.arc, Arc::Shortest);
}

TEST(Scene, RefusesBadFilesNamingTheJsonPath) {
  EXPECT_THAT(errorOf("{"), HasSubstr("lesson.json: not valid JSON"));
  // Found by fuzz_scene: nlohmann reports number overflow as out_of_range, not as a parse error.
  EXPECT_THAT(errorOf("1111111e1111111111"), HasSubstr("too large"));
  EXPECT_THAT(errorOf(R"({"keys": [{"rotation": "quat:1,0,0,0", "time": 1e999}]})"), HasSubstr("not valid JSON"));
  EXPECT_THAT(errorOf("[]"), HasSubstr("top level"));
  EXPECT_THAT(errorOf(R"({"keys": []})"), HasSubstr("keys: expected at least 2 keys"));
  EXPECT_THAT(errorOf(R"({"keys": [{"rotation": "quat:1,0,0,0"}, {"rotation": "quat:1,0,0"}]})"),
              HasSubstr("lesson.json: keys[1].rotation: 'quat:1,0,0': expected 4 numbers"));
  EXPECT_THAT(errorOf(R"({"keys": [{"rotation": "quat:1,0,0,0"}, {"rotation": 5}]})"),
              HasSubstr("keys[1].rotation: expected a string, got number"));
  EXPECT_THAT(errorOf(R"({"keys": [{"rotation": "quat:1,0,0,0"}, {"rotaton": "quat:1,0,0,0"}]})"),
              HasSubstr("keys[1].rotaton: unknown key"));
  EXPECT_THAT(errorOf(R"({"kees": []})"), HasSubstr("kees: unknown key"));
  EXPECT_THAT(errorOf(R"({"keys": [{"rotation": "quat:1,0,0,0", "time": 1}, {"rotation": "quat:1,0,0,0", "time": 1}]})"),
              HasSubstr("keys[1].time: must be greater"));
  EXPECT_THAT(errorOf(R"({"keys": [{"rotation": "quat:1,0,0,0", "time": 0}, {"rotation": "quat:1,0,0,0"}]})"),
              HasSubstr("every key has a \"time\" or none"));
  const std::string base = R"("keys": [{"rotation": "quat:1,0,0,0"}, {"rotation": "quat:0,1,0,0"}])";
  EXPECT_THAT(errorOf("{" + base + R"(, "steps": 0})"), HasSubstr("steps: must be in [1, 1000000]"));
  EXPECT_THAT(errorOf("{" + base + R"(, "steps": 1e9})"), HasSubstr("steps: expected an integer"));
  EXPECT_THAT(errorOf("{" + base + R"(, "steps": 2.5})"), HasSubstr("steps: expected an integer"));
  EXPECT_THAT(errorOf("{" + base + R"(, "methods": ["slerp", "sleep"]})"), HasSubstr("methods[1]: unknown method 'sleep'"));
  EXPECT_THAT(errorOf("{" + base + R"(, "methods": ["slerp", "slerp"]})"), HasSubstr("listed twice"));
  EXPECT_THAT(errorOf("{" + base + R"(, "methods": []})"), HasSubstr("at least one"));
  EXPECT_THAT(errorOf("{" + base + R"(, "arc": "long"})"), HasSubstr("arc: expected \"shortest\" or \"longest\""));
  EXPECT_THAT(errorOf("{" + base + R"(, "name": 3})"), HasSubstr("name: expected a string"));
  EXPECT_THAT(errorOf(kTwoKeys), HasSubstr("(accepted)"));
}

TEST(Scene, MissingFileIsAnError) {
  EXPECT_THROW(loadScene("/nonexistent/scene.json"), InvalidInput);
}

TEST(Scene, SamplingWalksEveryKeyContinuously) {
  const Scene scene = parseScene(R"({"keys": [
      {"rotation": "axis-angle:0,0,1,0", "time": 0},
      {"rotation": "axis-angle:0,0,1,170", "time": 1},
      {"rotation": "axis-angle:0,0,1,340", "time": 3}],
    "methods": ["slerp", "nlerp", "lerp"], "steps": 30})", "x");
  for (const Method& m : scene.methods) {
    const auto samples = sampleScene(scene, m);
    ASSERT_EQ(samples.size(), 31u);
    EXPECT_DOUBLE_EQ(samples.front().t, 0.0);
    EXPECT_DOUBLE_EQ(samples.back().t, 3.0);
    EXPECT_DOUBLE_EQ(samples[10].t, 1.0);
    // Key 1 is reached exactly; consecutive samples stay on one hemisphere (no jump to -q).
    EXPECT_TRUE(test::sameRotation(samples[10].q.normalized(), scene.keys[1].rotation.quaternion(), 1e-15));
    for (std::size_t i = 1; i < samples.size(); ++i) EXPECT_GT(samples[i].q.dot(samples[i - 1].q), 0.0) << m.name();
  }
  // Slerp moves at 170 deg per unit of time, then 85.
  const auto slerp = sampleScene(scene, Method::parse("slerp"));
  EXPECT_NEAR(rotationDistance(slerp[0].q, slerp[1].q).degrees(), 17.0, 1e-10);
  EXPECT_NEAR(rotationDistance(slerp[20].q, slerp[21].q).degrees(), 8.5, 1e-10);
}

TEST(Scene, MatrixSamplesCarryTheirOrthogonalityError) {
  const Scene scene = parseScene(R"({"keys": [{"rotation": "axis-angle:0,0,1,90"}, {"rotation": "axis-angle:0,0,1,-90"}],
                                     "methods": ["matrix"], "steps": 2})", "x");
  const auto samples = sampleScene(scene, scene.methods[0]);
  ASSERT_TRUE(samples[1].determinant.has_value());
  EXPECT_NEAR(*samples[1].determinant, 0.0, 1e-15);
  EXPECT_NEAR(*samples[1].orthogonalityError, std::sqrt(2.0), 1e-15);
}

}  // namespace
}  // namespace quatviz
