// RBF shape editing: the handles land where they were moved, the thin-plate spline with its
// affine part reproduces any affine deformation exactly, and handle sets that cannot determine the
// deformation are refused by name.
#include "quatviz/rbf.hpp"

#include <gmock/gmock.h>

#include <random>
#include <set>

#include "quatviz/sampled_scene.hpp"
#include "test_support.hpp"

namespace quatviz {
namespace {

using ::testing::HasSubstr;

std::vector<Vector3<double>> randomPoints(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vector3<double>> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), u(rng));
  return p;
}

std::string errorOf(const std::vector<Vector3<double>>& handles, const std::vector<Vector3<double>>& moved, RbfOptions options = {}) {
  try {
    RbfDeformation d(handles, moved, options);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Rbf, EveryKernelPutsTheHandlesWhereTheyWereMoved) {
  std::mt19937 rng(3);
  const auto handles = randomPoints(rng, 12);
  auto moved = handles;
  for (auto& m : moved) m += randomPoints(rng, 1)[0] * 0.3;
  for (RbfKernel kernel : {RbfKernel::Gaussian, RbfKernel::Multiquadric, RbfKernel::InverseMultiquadric, RbfKernel::ThinPlate}) {
    for (bool affine : {false, true}) {
      const RbfDeformation d(handles, moved, {kernel, 0.8, affine});
      for (std::size_t j = 0; j < handles.size(); ++j) {
        EXPECT_LT((d.apply(handles[j]) - moved[j]).norm(), 1e-10) << rbfKernelName(kernel) << " " << affine << " " << j;
      }
      EXPECT_GT(d.condition(), 1);
      EXPECT_TRUE(std::isfinite(d.condition()));
    }
  }
}

TEST(Rbf, TheThinPlateSplineReproducesAnyAffineDeformationExactly) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const auto handles = randomPoints(rng, 8);
    Matrix3<double> a = Matrix3<double>::Random() * 0.5 + Matrix3<double>::Identity();
    const Vector3<double> b = Vector3<double>::Random();
    std::vector<Vector3<double>> moved;
    for (const auto& h : handles) moved.push_back(a * h + b);
    const RbfDeformation d(handles, moved, {RbfKernel::ThinPlate});
    // Everywhere, not only at the handles: the radial weights are zero.
    for (const auto& x : randomPoints(rng, 50)) EXPECT_LT((d.apply(x) - (a * x + b)).norm(), 1e-10);
  }
}

TEST(Rbf, HandleSetsThatCannotDetermineTheDeformationAreRefusedByName) {
  const std::vector<Vector3<double>> four{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  auto twice = four;
  twice.push_back({1, 0, 0});
  EXPECT_THAT(errorOf(twice, twice), HasSubstr("handles 1 and 4 coincide"));
  const std::vector<Vector3<double>> three{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THAT(errorOf(three, three), HasSubstr("needs 4 handles not all in one plane"));
  EXPECT_THAT(errorOf(three, three), HasSubstr("too few"));
  const std::vector<Vector3<double>> flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  EXPECT_THAT(errorOf(flat, flat), HasSubstr("lie in a plane"));
  // Without the affine part three handles are fine for a Gaussian.
  EXPECT_EQ(errorOf(three, three, {RbfKernel::Gaussian, 1, false}), "(accepted)");
  // A Gaussian far wider than the handles' spacing: every row nearly the same, refused with its condition number.
  std::vector<Vector3<double>> close;
  for (int i = 0; i < 10; ++i) close.push_back({0.001 * i, 0.0005 * i * i, 0.0001 * i * i * i});
  EXPECT_THAT(errorOf(close, close, {RbfKernel::Gaussian, 100, false}), HasSubstr("ill-conditioned (condition number"));
  EXPECT_THAT(errorOf(four, {{0, 0, 0}}), HasSubstr("4 handles but 1 moved points"));
  EXPECT_THAT(errorOf({{0, 0, NAN}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, four), HasSubstr("handle 0 is not finite"));
  EXPECT_THROW(parseRbfKernel("cubic"), InvalidInput);
  EXPECT_EQ(parseRbfKernel("inverse-multiquadric"), RbfKernel::InverseMultiquadric);
}

TEST(Icosphere, IsAClosedOutwardUnitSphereOfEvenTriangles) {
  for (int levels = 0; levels <= 4; ++levels) {
    const TriangleMesh m = icosphere(levels);
    ASSERT_EQ(m.triangles.size(), std::size_t(20) << (2 * levels));
    std::set<std::pair<int, int>> edges;
    double smallest = HUGE_VAL, largest = 0;
    for (const auto& v : m.vertices) EXPECT_NEAR(v.norm(), 1, 1e-15);
    for (const auto& [a, b, c] : m.triangles) {
      const auto &pa = m.vertices[std::size_t(a)], &pb = m.vertices[std::size_t(b)], &pc = m.vertices[std::size_t(c)];
      const Vector3<double> n = (pb - pa).cross(pc - pa);
      // Counter-clockwise from outside: the normal points away from the centre.
      EXPECT_GT(n.dot(pa + pb + pc), 0);
      smallest = std::min(smallest, n.norm()), largest = std::max(largest, n.norm());
      for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) edges.insert(std::minmax(p, q));
    }
    // Euler's formula for a closed surface of genus 0, and every edge shared by two triangles.
    EXPECT_EQ(long(m.vertices.size()) - long(edges.size()) + long(m.triangles.size()), 2);
    EXPECT_EQ(edges.size() * 2, m.triangles.size() * 3);
    EXPECT_LT(largest / smallest, 2.0);
  }
  EXPECT_THROW(icosphere(6), InvalidInput);
  EXPECT_THROW(icosphere(-1), InvalidInput);
}

std::string sceneError(const std::string& rbf) {
  try {
    // Read, then solved: the reader checks the handles, the sampled scene solves each kernel's system.
    const SampledScene sampled(parseScene(R"({"keys": [{"rotation": "quat:1,0,0,0"}, {"rotation": "axis-angle:0,0,1,90"}], "rbf": )" + rbf + "}", "r.json"));
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(RbfScene, TheLessonsEditPutsEveryHandleWhereItWasMovedWithEveryKernel) {
  const Scene scene = loadScene(std::filesystem::path(QUATVIZ_SCENE_DIR) / "rbf-editing.json");
  ASSERT_TRUE(scene.rbf);
  const auto& edit = *scene.rbf;
  const SampledScene sampled(scene);
  const auto& deformations = sampled.rbfDeformations();
  ASSERT_EQ(deformations.size(), allRbfKernels().size());
  EXPECT_EQ(sampled.work().rbfSolves, deformations.size());
  for (std::size_t k = 0; k < edit.kernels.size(); ++k) {
    EXPECT_EQ(deformations[k].options().kernel, edit.kernels[k]);
    for (std::size_t h = 0; h < edit.at.size(); ++h) EXPECT_LT((deformations[k].apply(edit.at[h]) - edit.to[h]).norm(), 1e-10) << k << " " << h;
  }
  // A handle without "to" is pinned.
  EXPECT_EQ(edit.to.back(), edit.at.back());
}

TEST(RbfScene, BadEditsAreRefusedNamingTheHandles) {
  EXPECT_EQ(sceneError(R"({"handles": [{"at": [1, 0, 0], "to": [1.5, 0, 0]}, {"at": [0, 1, 0]}, {"at": [1, 0, 0]}, {"at": [0, 0, 1]}]})"),
            "rbf.handles: handles 0 and 2 coincide");
  EXPECT_THAT(sceneError(R"({"handles": [{"at": [1, 0, 0], "to": [1.5, 0, 0]}, {"at": [0, 1, 0]}, {"at": [0, 0, 1]}]})"),
              HasSubstr("rbf.handles: RBF editing with an affine part needs 4 handles not all in one plane; handles 0 to 2 are too few"));
  EXPECT_THAT(sceneError(R"({"kernels": ["gaussian"], "handles": [{"at": [1, 0, 0], "to": [1.5, 0, 0]}, {"at": [0, 1, 0]}]})"), "(accepted)");
  EXPECT_THAT(sceneError(R"({"kernels": ["gaussian"], "scale": 1000, "handles": [{"at": [1, 0, 0], "to": [1.5, 0, 0]}, {"at": [1, 0.0001, 0]}]})"),
              HasSubstr("rbf.handles: with the gaussian kernel, the system for handles 0 to 1 is ill-conditioned"));
  EXPECT_THAT(sceneError(R"({"kernels": ["cubic"], "handles": [{"at": [1, 0, 0]}]})"), HasSubstr("rbf.kernels[0]: unknown RBF kernel 'cubic'"));
  EXPECT_THAT(sceneError(R"({"kernels": ["gaussian", "gaussian"], "handles": [{"at": [1, 0, 0]}]})"), HasSubstr("rbf.kernels[1]: kernel listed twice"));
  EXPECT_THAT(sceneError(R"({"kernels": [], "handles": [{"at": [1, 0, 0]}]})"), HasSubstr("rbf.kernels: expected an array of 1 to 4"));
  EXPECT_THAT(sceneError(R"({"scale": 0, "kernels": ["gaussian"], "handles": [{"at": [1, 0, 0]}]})"), HasSubstr("rbf.scale: must be within [0.001, 1000]"));
  EXPECT_THAT(sceneError(R"({"kernels": ["gaussian"], "handles": [{"at": [1, 0, 0], "to": [11, 0, 0]}]})"), HasSubstr("rbf.handles[0].to: must lie within 10"));
  EXPECT_THAT(sceneError(R"({"kernels": ["gaussian"], "handles": [{"to": [1, 0, 0]}]})"), HasSubstr("rbf.handles[0].at: missing"));
  EXPECT_THAT(sceneError(R"({"kernels": ["gaussian"], "handles": [{"at": [1, 0, 0], "from": [1, 0, 0]}]})"), HasSubstr("rbf.handles[0].from: unknown key"));
  EXPECT_THAT(sceneError(R"({"kernels": ["gaussian"], "handles": [{"at": [1, "x", 0]}]})"), HasSubstr("rbf.handles[0].at[1]"));
  EXPECT_THAT(sceneError(R"({"handles": []})"), HasSubstr("rbf.handles: expected an array of 1 to 64 handles"));
  EXPECT_THAT(sceneError(R"([])"), HasSubstr("rbf: expected an object"));
}

}  // namespace
}  // namespace quatviz
