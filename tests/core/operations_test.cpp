// The shared operations of the front-ends: each check made once, each error naming the argument
// it is about, so that the CLI and Python can spell it their own way.
#include "quatviz/app/operations.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "quatviz/metrics.hpp"
#include "quatviz/rotation_set.hpp"
#include "quatviz/spacetime.hpp"

namespace quatviz {
namespace {

using ::testing::HasSubstr;

/// The field of the InvalidInput `f` throws, or "(accepted)".
template <typename F>
std::string fieldOf(F&& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.field();
  }
  return "(accepted)";
}

app::KeyedSceneRequest twoKeys() {
  app::KeyedSceneRequest r;
  r.method = "slerp";
  r.keys = {std::string("quat:1,0,0,0"), std::string("axis-angle:0,0,1,90")};
  r.steps = 4;
  return r;
}

TEST(KeyedScene, BuildsTheSceneOfKeysTimesAndSteps) {
  app::KeyedSceneRequest r = twoKeys();
  r.keys.push_back(Quaternion<double>(0, 0, 0, 2));
  r.times = std::vector<double>{0, 1, 3};
  r.arc = Arc::Longest;
  const app::KeyedScene made = app::keyedScene(r);
  ASSERT_EQ(made.scene.keys.size(), 3u);
  EXPECT_EQ(made.scene.keys[2].text, "quat:0,0,0,1");
  EXPECT_EQ(made.scene.keys[2].time, 3);
  EXPECT_EQ(made.scene.steps, 4);
  EXPECT_EQ(made.scene.arc, Arc::Longest);
  EXPECT_EQ(made.scene.methods.front().name(), "slerp");
  // Without times, evenly over [0, 1].
  const app::KeyedScene even = app::keyedScene(twoKeys());
  EXPECT_EQ(even.scene.keys[1].time, 1);
}

TEST(KeyedScene, RefusesNamingTheArgument) {
  auto with = [](auto change) {
    return fieldOf([&] {
      app::KeyedSceneRequest r = twoKeys();
      change(r);
      (void)app::keyedScene(r);
    });
  };
  EXPECT_EQ(with([](auto& r) { r.steps = 0; }), "steps");
  EXPECT_EQ(with([](auto& r) { r.steps = kMaxSteps; }), "(accepted)");
  EXPECT_EQ(with([](auto& r) { r.steps = kMaxSteps + 1LL; }), "steps");
  EXPECT_EQ(with([](auto& r) { r.method = "sleep"; }), "method");
  EXPECT_EQ(with([](auto& r) { r.keys.pop_back(); }), "keys");
  EXPECT_EQ(with([](auto& r) { r.keys.assign(kMaxKeys + 1, std::string("quat:1,0,0,0")); }), "keys");
  EXPECT_EQ(with([](auto& r) { r.keys[1] = std::string("quat:0,0,0"); }), "keys[1]");
  EXPECT_EQ(with([](auto& r) { r.keys[1] = Quaternion<double>(0, 0, 0, 0); }), "keys[1]");
  EXPECT_EQ(with([](auto& r) { r.times = std::vector<double>{0}; }), "times");
  EXPECT_EQ(with([](auto& r) { r.times = std::vector<double>{1, 1}; }), "times[1]");
  EXPECT_EQ(with([](auto& r) { r.times = std::vector<double>{0, 1e308}; }), "times[1]");
}

TEST(KeyedScene, SaysWhichKeyWarned) {
  app::KeyedSceneRequest r = twoKeys();
  r.keys[1] = std::string("quat:2,0,0,0");
  const app::KeyedScene made = app::keyedScene(r);
  ASSERT_EQ(made.warnings.size(), 1u);
  EXPECT_EQ(made.warnings[0].key, 1u);
}

TEST(Fields, EachFrontEndSpellsThemItsOwnWay) {
  const app::FieldSpelling cli{{{"keys[0]", "--from"}, {"keys[1]", "--to"}, {"time", "--t"}}, "--"};
  auto renamed = [&](const InvalidInput& e) { return std::string(app::renamedField(e, cli).what()); };
  EXPECT_EQ(renamed(InvalidInput("steps", "must be in [1, 1000000], got 0")), "--steps: must be in [1, 1000000], got 0");
  EXPECT_EQ(renamed(InvalidInput("keys[0]", "bad")), "--from: bad");
  EXPECT_EQ(renamed(InvalidInput("keys[2]", "bad")), "--keys[2]: bad");
  EXPECT_EQ(renamed(InvalidInput("time", "must be finite")), "--t: must be finite");
  EXPECT_EQ(renamed(InvalidInput("times[1]", "bad")), "--times[1]: bad");
  // What a file said, and what names no field, stay as they are.
  EXPECT_EQ(renamed(InvalidInput("keys[1].rotation", "bad", "a.json")), "a.json: keys[1].rotation: bad");
  EXPECT_EQ(renamed(InvalidInput("no field here")), "no field here");
}

TEST(QuaternionText, ReadsBackAsTheSameRotation) {
  const Quaternion<double> q(0.5, 0.5, -0.5, 0.5);
  EXPECT_EQ(app::quaternionText(q), "quat:0.5,0.5,-0.5,0.5");
  EXPECT_EQ(parseRotation(app::quaternionText(q)).key.quaternion().coeffs(), q.coeffs());
  EXPECT_THROW((void)app::quaternionText(Quaternion<double>(0, 0, 0, 0)), InvalidInput);
}

TEST(Curves, ArcLengthAndReparameterization) {
  const PositionCurve<double> line =
      app::bezierCurve({Vector3<double>(0, 0, 0), Vector3<double>(1, 0, 0), Vector3<double>(2, 0, 0), Vector3<double>(3, 0, 0)});
  EXPECT_NEAR(app::arcLength(line, "gauss").length, 3, 1e-12);
  EXPECT_NEAR(app::arcLength(line, "table", std::nullopt, 50).length, 3, 1e-9);
  const auto rows = app::reparameterize(line, 4, Easing<double>());
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_NEAR(rows[2].s, 1.5, 1e-9);
  EXPECT_NEAR(rows[2].point.x(), 1.5, 1e-9);
  EXPECT_EQ(rows.back().t, 1);

  EXPECT_EQ(fieldOf([] { (void)app::bezierCurve({Vector3<double>::Zero(), Vector3<double>::Zero()}); }), "points");
  EXPECT_EQ(fieldOf([&] { (void)app::arcLength(line, "simpson"); }), "method");
  EXPECT_EQ(fieldOf([&] { (void)app::arcLength(line, "gauss", 0.0); }), "tolerance");
  EXPECT_EQ(fieldOf([&] { (void)app::arcLength(line, "gauss", std::nullopt, 10); }), "samples");
  EXPECT_EQ(fieldOf([&] { (void)app::arcLength(line, "table", 1e-6); }), "tolerance");
  EXPECT_EQ(fieldOf([&] { (void)app::arcLength(line, "table", std::nullopt, 0); }), "samples");
  EXPECT_EQ(fieldOf([&] { (void)app::arcLength(line, "table", std::nullopt, kMaxArcLengthTable + 1LL); }), "samples");
  EXPECT_EQ(fieldOf([&] { (void)app::reparameterize(line, 0, Easing<double>()); }), "steps");
}

TEST(Drift, ThreeStrategiesInEitherPrecision) {
  const IncrementalDrift d = app::runDrift(Vector3<double>(0, 0, 2), 1.0, 100, app::Precision::Double);
  ASSERT_EQ(d.runs.size(), 3u);
  EXPECT_EQ(d.runs[0].strategy, IncrementalStrategy::RotateObject);
  EXPECT_EQ(d.runs[0].errorToExact.size(), 100u);
  // The rebuilt matrix stays a rotation; float drifts more than double.
  EXPECT_LT(d.runs[2].orthogonalityError.back(), 1e-12);
  const IncrementalDrift f = app::runDrift(Vector3<double>(0, 0, 1), 1.0, 1000, app::Precision::Float);
  EXPECT_GT(f.runs[1].orthogonalityError.back(), 1e-9);
  // An axis of subnormal components still has a direction.
  EXPECT_NO_THROW((void)app::runDrift(Vector3<double>(5e-324, 5e-324, 0), 1.0, 10, app::Precision::Float));
  EXPECT_EQ(fieldOf([] { (void)app::runDrift(Vector3<double>::Zero(), 1.0, 10, app::Precision::Float); }), "axis");
  EXPECT_EQ(fieldOf([] { (void)app::runDrift(Vector3<double>(0, 0, 1), NAN, 10, app::Precision::Float); }), "degreesPerFrame");
  EXPECT_EQ(fieldOf([] { (void)app::runDrift(Vector3<double>(0, 0, 1), 1.0, 0, app::Precision::Float); }), "frames");
  EXPECT_EQ(fieldOf([] { (void)app::runDrift(Vector3<double>(0, 0, 1), 1.0, kMaxIncrementalFrames + 1LL, app::Precision::Float); }), "frames");
}

TEST(Lessons, TheLecturesOrderThenTheOtherScenes) {
  const app::LessonCatalogue c = app::lessonCatalogue({"/nonexistent/scenes", QUATVIZ_SCENE_DIR});
  EXPECT_EQ(c.directory, std::filesystem::path(QUATVIZ_SCENE_DIR));
  const auto lecture = c.lecture();
  ASSERT_FALSE(lecture.empty());
  EXPECT_EQ(lecture.front().name, "default");
  EXPECT_TRUE(std::filesystem::exists(lecture.front().file));
  EXPECT_FALSE(lecture.front().title.empty());
  EXPECT_EQ(c.find("lerp-vs-slerp").name, "lerp-vs-slerp");
  EXPECT_EQ(fieldOf([&] { (void)c.find("no-such-lesson"); }), "name");
  EXPECT_THROW((void)app::lessonCatalogue({"/nonexistent/scenes"}), InvalidInput);
}

TEST(SampleTimes, OneCheckForMetricsVelocitiesAndSpaceTime) {
  const std::vector<Quaternion<double>> q(3, Quaternion<double>());
  EXPECT_EQ(fieldOf([&] { (void)measurePath(q, std::vector<double>{0, 1}); }), "times");
  EXPECT_EQ(fieldOf([&] { (void)measurePath(q, std::vector<double>{0, 1, 1}); }), "times[2]");
  EXPECT_EQ(fieldOf([&] { (void)angularVelocities(q, {0, 2, 1}); }), "times[2]");
  EXPECT_EQ(fieldOf([&] { (void)spaceTimeGrid({0, 0}, 4); }), "keyTimes[1]");
  EXPECT_EQ(fieldOf([&] { (void)spaceTimeGrid({0}, 4); }), "keyTimes");
  EXPECT_THAT(fieldOf([&] { (void)measurePath(q, std::vector<double>{0, 1, 2}); }), HasSubstr("accepted"));
}

}  // namespace
}  // namespace quatviz
