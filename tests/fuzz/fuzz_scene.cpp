// Scene files: any bytes are either refused with InvalidInput or give a valid scene whose every
// method samples to finite quaternions.
#include <cstdint>
#include <optional>
#include <utility>
#include <string>

#include "fuzz_support.hpp"
#include "quatviz/sampled_scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatviz;
  Scene scene;
  try {
    scene = parseScene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const InvalidInput&) {
    return 0;
  }
  QUATVIZ_FUZZ_REQUIRE(scene.keys.size() >= 2 && scene.keys.size() <= kMaxKeys);
  QUATVIZ_FUZZ_REQUIRE(scene.steps >= 1 && scene.steps <= kMaxSteps);
  for (std::size_t i = 0; i < scene.keys.size(); ++i) {
    const auto& q = scene.keys[i].rotation.quaternion();
    QUATVIZ_FUZZ_REQUIRE(q.isFinite() && std::abs(q.norm() - 1) < 1e-12);
    if (i > 0) QUATVIZ_FUZZ_REQUIRE(scene.keys[i].time > scene.keys[i - 1].time);
  }
  scene.steps = std::min(scene.steps, 16);
  // The RBF edit is solved (and may be refused) on its own below.
  std::optional<Scene::RbfEdit> rbf = std::exchange(scene.rbf, std::nullopt);
  for (const Method& m : scene.methods) {
    Scene one = scene;
    one.methods = {m};
    try {
      const SampledScene sampled(one);
      for (const auto& s : sampled.paths()[0].samples) {
        QUATVIZ_FUZZ_REQUIRE(s.q.isFinite() && std::isfinite(s.t));
        // Raw lerp is not unit by design; incremental drifts in single precision by design.
        const double tolerance = m.kind == MethodKind::Incremental ? 1e-3 : 1e-9;
        if (m.kind != MethodKind::Lerp) QUATVIZ_FUZZ_REQUIRE(std::abs(s.q.norm() - 1) < tolerance);
      }
    } catch (const InvalidInput&) {
      // nlerp through the origin (exactly antipodal keys the long way) is refused by design.
      QUATVIZ_FUZZ_REQUIRE(m.kind == MethodKind::Nlerp);
    }
  }
  // An RBF edit is solved or refused about its handles; one that was solved moves every handle
  // finitely, and where the system is well conditioned, to where it was moved.
  if (rbf) {
    const auto& edit = *rbf;
    scene.rbf = rbf;
    scene.methods.resize(1);
    std::optional<SampledScene> solved;
    try {
      solved.emplace(scene);
    } catch (const InvalidInput& e) {
      QUATVIZ_FUZZ_REQUIRE(e.field() == "rbf.handles" || scene.methods[0].kind == MethodKind::Nlerp);
      return 0;
    }
    const SampledScene& sampled = *solved;
    QUATVIZ_FUZZ_REQUIRE(sampled.rbfDeformations().size() == edit.kernels.size());
    for (const auto& deformation : sampled.rbfDeformations()) {
      for (std::size_t h = 0; h < edit.at.size(); ++h) {
        const Vector3<double> landed = deformation.apply(edit.at[h]);
        QUATVIZ_FUZZ_REQUIRE(landed.allFinite());
        if (deformation.condition() < 1e8) QUATVIZ_FUZZ_REQUIRE((landed - edit.to[h]).norm() <= 1e-6 * (1 + edit.to[h].norm() + edit.at[h].norm()));
      }
    }
  }
  return 0;
}
