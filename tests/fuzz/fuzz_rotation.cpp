// ROT text, method and order names: refused with InvalidInput or parsed to a unit quaternion that
// every output format reproduces.
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "quatviz/method.hpp"
#include "quatviz/rotation_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatviz;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)Method::parse(text);
  } catch (const InvalidInput&) {
  }
  ParsedRotation parsed;
  try {
    parsed = parseRotation(text);
  } catch (const InvalidInput&) {
    return 0;
  }
  const Quaternion<double>& q = parsed.key.quaternion();
  QUATVIZ_FUZZ_REQUIRE(q.isFinite() && std::abs(q.norm() - 1) < 1e-12);
  for (const std::string& format : allRotationFormats()) {
    const std::string out = formatRotation(parsed.key, format);
    const Quaternion<double> back = parseRotation(out).key.quaternion();
    QUATVIZ_FUZZ_REQUIRE(std::abs(std::abs(back.dot(q)) - 1) < 1e-9);
  }
  return 0;
}
