// The CSV read by `quatviz project`: refused with InvalidInput or read into samples whose every
// projection is finite.
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_support.hpp"
#include "quatviz/projection.hpp"
#include "quatviz/sample_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatviz;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<TimedSample> samples;
  try {
    samples = readSampleCsv(in);
  } catch (const InvalidInput&) {
    return 0;
  }
  std::vector<Quaternion<double>> qs;
  for (const auto& s : samples) {
    QUATVIZ_FUZZ_REQUIRE(std::isfinite(s.t) && s.q.isFinite());
    qs.push_back(s.q);
  }
  for (ProjectionKind kind : {ProjectionKind::Stereographic, ProjectionKind::LogBall, ProjectionKind::Hemisphere,
                              ProjectionKind::Hopf}) {
    Projection p;
    p.kind = kind;
    try {
      const auto path = project(qs, p);
      for (const auto& x : path.points) QUATVIZ_FUZZ_REQUIRE(x.allFinite());
    } catch (const InvalidInput&) {
      // zero samples cannot be projected, and say so
    }
  }
  return 0;
}
