// quatviz slerp against Eigen's on the same inputs, nlerp, and sampling a whole path.
// Run: build/release/tests/bench/core_bench
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "quatviz/interpolation.hpp"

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

void SamplePath1024Quatviz(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const quatviz::SlerpPath<double> path(in.a[i], in.b[i]);
    benchmark::DoNotOptimize(path.sample(1023));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations() * 1024);
}
BENCHMARK(SamplePath1024Quatviz);

void SamplePath1024Eigen(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  std::vector<Eigen::Quaterniond> out(1024);
  for (auto _ : state) {
    for (int k = 0; k < 1024; ++k) out[k] = in.ea[i].slerp(k / 1023.0, in.eb[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations() * 1024);
}
BENCHMARK(SamplePath1024Eigen);

}  // namespace

BENCHMARK_MAIN();
