// Sampling benchmarks on the same random inputs: one slerp, nlerp, and whole paths of N samples
// (quatviz batch recurrence, quatviz exact per sample, a loop of Eigen's slerp, a loop of glm's).
// Every path benchmark reports max_error: the largest coefficient error against slerp evaluated
// in long double. Run: build/release/tests/bench/core_bench
#include <benchmark/benchmark.h>

#include <glm/gtc/quaternion.hpp>
#include <random>
#include <vector>

#include "quatviz/batch.hpp"
#include "quatviz/conversions.hpp"
#include "quatviz/orientation_curve.hpp"
#include "quatviz/spacetime.hpp"

namespace {

using quatviz::Quaternion;

struct Inputs {
  std::vector<Quaternion<double>> a, b;
  std::vector<Eigen::Quaterniond> ea, eb;
  std::vector<double> t;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs r;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n;
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 4096; ++i) {
      Eigen::Vector4d c(n(rng), n(rng), n(rng), n(rng)), d(n(rng), n(rng), n(rng), n(rng));
      c.normalize();
      d.normalize();
      r.a.push_back(Quaternion<double>::fromCoeffs(c));
      r.b.push_back(Quaternion<double>::fromCoeffs(d));
      r.ea.push_back(r.a.back().toEigen());
      r.eb.push_back(r.b.back().toEigen());
      r.t.push_back(u(rng));
    }
    return r;
  }();
  return in;
}

/// Slerp of path i at t in long double: the reference for max_error.
Eigen::Matrix<long double, 4, 1> exactSlerp(std::size_t i, long double t) {
  Eigen::Matrix<long double, 4, 1> a = inputs().a[i].coeffs().cast<long double>();
  Eigen::Matrix<long double, 4, 1> b = inputs().b[i].coeffs().cast<long double>();
  if (a.dot(b) < 0) b = -b;
  const long double w = std::acos(std::min<long double>(1, a.dot(b)));
  return (a * std::sin((1 - t) * w) + b * std::sin(t * w)) / std::sin(w);
}

template <typename Sampler>
double maxError(std::size_t n, Sampler&& sample) {
  double worst = 0;
  for (std::size_t i = 0; i < 16; ++i) {
    const std::vector<Eigen::Vector4d> out = sample(i, n);
    for (std::size_t k = 0; k < n; ++k) {
      const long double t = n == 1 ? 0 : static_cast<long double>(k) / static_cast<long double>(n - 1);
      worst = std::max(worst, double((out[k].cast<long double>() - exactSlerp(i, t)).cwiseAbs().maxCoeff()));
    }
  }
  return worst;
}

std::vector<Eigen::Vector4d> batchSlerp(std::size_t i, std::size_t n) {
  std::vector<Eigen::Vector4d> out(n);
  quatviz::SlerpFrame<double>(inputs().a[i], inputs().b[i]).sampleUniform(out);
  return out;
}

std::vector<Eigen::Vector4d> exactPerSample(std::size_t i, std::size_t n) {
  std::vector<Eigen::Vector4d> out(n);
  const quatviz::SlerpPath<double> path(inputs().a[i], inputs().b[i]);
  for (std::size_t k = 0; k < n; ++k) out[k] = path.value(k + 1 == n ? 1.0 : double(k) / double(n - 1)).coeffs();
  return out;
}

std::vector<Eigen::Vector4d> eigenLoop(std::size_t i, std::size_t n) {
  std::vector<Eigen::Vector4d> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Quaterniond q = inputs().ea[i].slerp(double(k) / double(n - 1), inputs().eb[i]);
    out[k] = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  }
  return out;
}

glm::dquat toGlm(const Quaternion<double>& q) { return glm::dquat(q.w(), q.x(), q.y(), q.z()); }

std::vector<Eigen::Vector4d> glmLoop(std::size_t i, std::size_t n) {
  std::vector<Eigen::Vector4d> out(n);
  const glm::dquat a = toGlm(inputs().a[i]), b = toGlm(inputs().b[i]);
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dquat q = glm::slerp(a, b, double(k) / double(n - 1));
    out[k] = Eigen::Vector4d(q.w, q.x, q.y, q.z);
  }
  return out;
}

// --- single evaluations ---------------------------------------------------------------------

void SingleSlerpQuatviz(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(quatviz::slerp(in.a[i], in.b[i], in.t[i]));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(SingleSlerpQuatviz);

void SingleSlerpEigen(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.ea[i].slerp(in.t[i], in.eb[i]));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(SingleSlerpEigen);

void SingleNlerpQuatviz(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(quatviz::NlerpPath<double>(in.a[i], in.b[i]).value(in.t[i]));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(SingleNlerpQuatviz);

// --- whole paths of N samples ---------------------------------------------------------------

void PathBatchSlerp(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<Eigen::Vector4d> out(n);
  std::size_t i = 0;
  for (auto _ : state) {
    quatviz::SlerpFrame<double>(inputs().a[i], inputs().b[i]).sampleUniform(out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
  state.counters["max_error"] = maxError(n, batchSlerp);
}

void PathExactSlerpPerSample(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<Eigen::Vector4d> out(n);
  std::size_t i = 0;
  for (auto _ : state) {
    const quatviz::SlerpPath<double> path(inputs().a[i], inputs().b[i]);
    for (std::size_t k = 0; k < n; ++k) out[k] = path.value(double(k) / double(n - 1)).coeffs();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
  state.counters["max_error"] = maxError(n, exactPerSample);
}

void PathEigenSlerpLoop(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<Eigen::Quaterniond> out(n);
  std::size_t i = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < n; ++k) out[k] = inputs().ea[i].slerp(double(k) / double(n - 1), inputs().eb[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
  state.counters["max_error"] = maxError(n, eigenLoop);
}

void PathGlmSlerpLoop(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<glm::dquat> out(n);
  std::size_t i = 0;
  for (auto _ : state) {
    const glm::dquat a = toGlm(inputs().a[i]), b = toGlm(inputs().b[i]);
    for (std::size_t k = 0; k < n; ++k) out[k] = glm::slerp(a, b, double(k) / double(n - 1));
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
  state.counters["max_error"] = maxError(n, glmLoop);
}

/// n times t = k/(n-1) eased by smoothstep.
std::vector<double> smoothstepTimes(std::size_t n) {
  std::vector<double> times(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = double(k) / double(n - 1);
    times[k] = t * t * (3 - 2 * t);
  }
  return times;
}

/// Eased timing (smoothstep): exact samples at uneven times.
void PathTimedSlerp(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<double> times = smoothstepTimes(n);
  std::vector<Eigen::Vector4d> out(n);
  std::size_t i = 0;
  for (auto _ : state) {
    quatviz::SlerpFrame<double>(inputs().a[i], inputs().b[i]).sampleAt(times, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
}

void PathTimedEigenSlerpLoop(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<double> times = smoothstepTimes(n);
  std::vector<Eigen::Quaterniond> out(n);
  std::size_t i = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < n; ++k) out[k] = inputs().ea[i].slerp(times[k], inputs().eb[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
}

/// Space-time optimization of 5 keys (rest ends) against sampling squad through the same keys at
/// the same grid, the smooth curve it is compared with.
struct FiveKeys {
  std::vector<quatviz::Quaternion<double>> keys;
  std::vector<double> times{0, 0.7, 1.5, 2.0, 3.1};
  FiveKeys() {
    const double axes[5][4] = {{0, 0, 1, 0}, {1, 0, 0, 90}, {0, 1, 1, 160}, {1, -1, 0.5, 60}, {0.3, 0.2, 1, 200}};
    for (const auto& a : axes) {
      keys.push_back(quatviz::quaternionFromAxisAngle<double>(Eigen::Vector3d(a[0], a[1], a[2]).normalized(),
                                                              quatviz::Angle<double>::degrees(a[3])));
    }
  }
};

void SpaceTimeFiveKeys(benchmark::State& state) {
  const FiveKeys k;
  for (auto _ : state) {
    auto path = quatviz::optimizeSpaceTime(k.keys, k.times, static_cast<int>(state.range(0)), quatviz::EndCondition::Rest);
    benchmark::DoNotOptimize(path.samples.data());
    state.counters["iterations"] = path.iterations;
  }
}

void SquadFiveKeys(benchmark::State& state) {
  const FiveKeys k;
  const std::vector<double> grid = quatviz::spaceTimeGrid(k.times, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const quatviz::OrientationCurve<double> curve(quatviz::MethodKind::Squad, k.keys, quatviz::KeyTimes<double>(k.times));
    std::vector<quatviz::Quaternion<double>> q;
    for (double t : grid) q.push_back(curve.value(t));
    benchmark::DoNotOptimize(q.data());
  }
}

BENCHMARK(SpaceTimeFiveKeys)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(SquadFiveKeys)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(PathBatchSlerp)->Arg(64)->Arg(1024)->Arg(65536);
BENCHMARK(PathTimedSlerp)->Arg(1024);
BENCHMARK(PathTimedEigenSlerpLoop)->Arg(1024);
BENCHMARK(PathExactSlerpPerSample)->Arg(64)->Arg(1024)->Arg(65536);
BENCHMARK(PathEigenSlerpLoop)->Arg(64)->Arg(1024)->Arg(65536);
BENCHMARK(PathGlmSlerpLoop)->Arg(64)->Arg(1024)->Arg(65536);

}  // namespace

BENCHMARK_MAIN();
