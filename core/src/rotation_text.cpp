#include "quatviz/rotation_text.hpp"

#include <algorithm>
#include <cctype>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace quatviz {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

/// Exactly `count` comma-separated finite numbers; `names` label them in messages.
std::vector<double> parseList(std::string_view rot, std::string_view body, std::size_t count, const char* names) {
  const auto parts = splitFields(body, ',');
  if (parts.size() != count) {
    throw InvalidInput(quoted(rot) + ": expected " + std::to_string(count) + " numbers (" + names +
                       "), got " + std::to_string(parts.size()));
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    try {
      values.push_back(parseNumber(parts[i], "number " + std::to_string(i + 1)));
    } catch (const InvalidInput& e) {
      throw InvalidInput(quoted(rot) + ": " + e.what());
    }
  }
  return values;
}

/// An angle in degrees less whole double turns (720 deg, after which a quaternion repeats, sign
/// and all), exactly: fmod is exact in IEEE arithmetic, while deg * pi / 180 of a huge angle is
/// rounded by more than a turn before sin and cos ever see it.
Angle<double> sameTurn(double degrees) { return Angle<double>::degrees(std::fmod(degrees, 720.0)); }

/// The triad with each angle less whole double turns (see sameTurn).
EulerAngles<double> sameTurns(EulerAngles<double> e, const std::vector<double>& degrees) {
  for (int i = 0; i < 3; ++i) e.angles[i] = sameTurn(degrees[std::size_t(i)]);
  return e;
}

EulerAngles<double> parseTriad(std::string_view rot, std::string_view rest, AngleConvention convention, std::vector<double>& degrees) {
  const std::size_t colon = rest.find(':');
  if (colon == std::string_view::npos) {
    throw InvalidInput(quoted(rot) + ": expected ORDER:a,b,c (e.g. XYZ:10,20,30)");
  }
  EulerAngles<double> e;
  e.convention = convention;
  try {
    e.order = AxisOrder::parse(rest.substr(0, colon));
  } catch (const InvalidInput& err) {
    throw InvalidInput(quoted(rot) + ": " + err.what());
  }
  degrees = parseList(rot, rest.substr(colon + 1), 3, "a,b,c in degrees");
  for (int i = 0; i < 3; ++i) e.angles[i] = Angle<double>::degrees(degrees[std::size_t(i)]);
  return e;
}

}  // namespace

std::string scipySequence(AngleConvention convention, const AxisOrder& order) {
  std::string name = order.name();
  if (convention == AngleConvention::Fixed) {
    for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
  }
  return name;
}

std::pair<AngleConvention, AxisOrder> parseScipySequence(std::string_view sequence) {
  const bool upper = std::all_of(sequence.begin(), sequence.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
  const bool lower = std::all_of(sequence.begin(), sequence.end(), [](char c) { return c >= 'a' && c <= 'z'; });
  if (sequence.empty() || !(upper || lower)) {
    throw InvalidInput("scipy sequence " + quoted(sequence) + ": expected three axes all in capitals (intrinsic, \"XYZ\") or all in lower case (extrinsic, \"xyz\")");
  }
  try {
    return {upper ? AngleConvention::Euler : AngleConvention::Fixed, AxisOrder::parse(sequence)};
  } catch (const InvalidInput& e) {
    throw InvalidInput("scipy sequence " + quoted(sequence) + ": " + e.what());
  }
}

std::vector<std::string> splitFields(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find(separator, start);
    parts.emplace_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

double parseNumber(std::string_view text, const std::string& what) {
  std::string_view s = trim(text);
  // One sign at most: "+1" and "-1", never "+-1".
  if (s.starts_with('+') && !(s.size() > 1 && (s[1] == '-' || s[1] == '+'))) s.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  const bool whole = !s.empty() && end == s.data() + s.size();
  if (whole && error == std::errc::result_out_of_range) {
    // Too large is not finite; too small is 0 (or the nearest subnormal), as JSON reads it.
    const double read = std::strtod(std::string(s).c_str(), nullptr);
    if (!std::isfinite(read)) throw InvalidInput(what + " " + quoted(text) + " is not finite");
    return read;
  }
  if (!whole || error != std::errc()) throw InvalidInput(what + " " + quoted(text) + " is not a number");
  if (!std::isfinite(value)) throw InvalidInput(what + " " + quoted(text) + " is not finite");
  return value;
}

std::string quoted(std::string_view text) {
  // Short and on one line: control characters escaped, long input cut (at a character boundary).
  constexpr std::size_t kShown = 60;
  std::string out = "'";
  std::size_t shown = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (shown >= kShown && (c & 0xC0) != 0x80) {
      out += "…' (" + std::to_string(text.size()) + " bytes)";
      return out;
    }
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
    if ((c & 0xC0) != 0x80) ++shown;
  }
  return out + "'";
}

std::string formatNumber(double value) {
  // The fewest digits that read back to the same double (0.7, not 0.69999999999999996).
  char buffer[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value + 0.0);
    if (digits == 17 || std::strtod(buffer, nullptr) == value || !std::isfinite(value)) break;
  }
  return buffer;
}

ParsedRotation parseRotation(std::string_view rot) {
  const std::string shown = quoted(rot);
  const std::size_t colon = rot.find(':');
  if (colon == std::string_view::npos) {
    throw InvalidInput("rotation " + shown +
                       " has no kind; expected quat:, axis-angle:, euler:, fixed:, scipy: or matrix:");
  }
  const std::string_view kind = rot.substr(0, colon), body = rot.substr(colon + 1);
  ParsedRotation result;
  if (kind == "quat") {
    const auto v = parseList(rot, body, 4, "w,x,y,z");
    const Quaternion<double> q(v[0], v[1], v[2], v[3]);
    // Any non-zero length: scaled before its norm is taken, which would overflow past 1e154.
    const double largest = q.coeffs().cwiseAbs().maxCoeff();
    if (!(largest > 0)) throw InvalidInput(shown + ": a zero quaternion is not a rotation");
    const double n = largest * (q.coeffs() / largest).norm();
    if (std::abs(n - 1) > kQuaternionNormWarning) {
      result.warnings.push_back("warning: " + shown + " has norm " + (std::isfinite(n) ? formatNumber(n) : std::string("beyond 1.8e308")) +
                                "; normalized to unit length");
    }
    result.key = KeyRotation<double>::fromQuaternion(q);
  } else if (kind == "axis-angle") {
    const auto v = parseList(rot, body, 4, "x,y,z,DEG");
    const Vector3<double> axis(v[0], v[1], v[2]);
    if ((axis.array() == 0.0).all() && v[3] != 0) {
      throw InvalidInput(shown + ": a zero axis cannot turn by " + formatNumber(v[3]) + " deg");
    }
    result.key = KeyRotation<double>::fromAxisAngle(axis, Angle<double>::degrees(v[3]), sameTurn(v[3]));
  } else if (kind == "euler" || kind == "fixed") {
    const auto convention = kind == "euler" ? AngleConvention::Euler : AngleConvention::Fixed;
    std::vector<double> degrees;
    const EulerAngles<double> e = parseTriad(rot, body, convention, degrees);
    result.key = KeyRotation<double>::fromEuler(e, sameTurns(e, degrees));
  } else if (kind == "scipy") {
    const std::size_t sequenceEnd = body.find(':');
    if (sequenceEnd == std::string_view::npos) throw InvalidInput(shown + ": expected scipy:SEQ:a,b,c (e.g. scipy:xyz:10,20,30)");
    std::pair<AngleConvention, AxisOrder> convention{AngleConvention::Euler, AxisOrder(Axis::X, Axis::Y, Axis::Z)};
    try {
      convention = parseScipySequence(body.substr(0, sequenceEnd));
    } catch (const InvalidInput& e) {
      throw InvalidInput(shown + ": " + e.what());
    }
    EulerAngles<double> e;
    e.convention = convention.first;
    e.order = convention.second;
    const auto v = parseList(rot, body.substr(sequenceEnd + 1), 3, "a,b,c in degrees");
    for (int i = 0; i < 3; ++i) e.angles[i] = Angle<double>::degrees(v[i]);
    result.key = KeyRotation<double>::fromEuler(e, sameTurns(e, v));
  } else if (kind == "matrix") {
    const auto v = parseList(rot, body, 9, "r00,r01,r02,r10,r11,r12,r20,r21,r22");
    Matrix3<double> m;
    m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
    try {
      result.key = KeyRotation<double>::fromMatrix(m, kMatrixTolerance);
    } catch (const InvalidInput& e) {
      throw InvalidInput(shown + ": " + e.what() + "; a rotation must be within 1e-6");
    }
  } else {
    throw InvalidInput("rotation " + shown + ": unknown kind " + quoted(kind) +
                       "; expected quat, axis-angle, euler, fixed, scipy or matrix");
  }
  return result;
}

std::string formatRotation(const KeyRotation<double>& key, std::string_view format) {
  auto join = [](std::initializer_list<double> values) {
    std::string out;
    for (double v : values) {
      if (!out.empty()) out += ',';
      out += formatNumber(v);
    }
    return out;
  };
  // The key's own quaternion, the one `sample` starts from: w >= 0 only for matrix input.
  const Quaternion<double>& q = key.quaternion();
  if (format == "quat") return "quat:" + join({q.w(), q.x(), q.y(), q.z()});
  if (format == "matrix") {
    const Matrix3<double> r = matrixFromQuaternion(key.quaternion());
    return "matrix:" + join({r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)});
  }
  if (format == "axis-angle") {
    const AxisAngle<double> aa = axisAngleFromQuaternion(canonical(key.quaternion()), Vector3<double>::UnitX());
    return "axis-angle:" + join({aa.axis.x(), aa.axis.y(), aa.axis.z(), aa.angle.degrees()});
  }
  for (auto [prefix, convention] : {std::pair{std::string_view("euler:"), AngleConvention::Euler},
                                    std::pair{std::string_view("fixed:"), AngleConvention::Fixed}}) {
    if (format.starts_with(prefix)) {
      const AxisOrder order = AxisOrder::parse(format.substr(prefix.size()));
      const auto e = eulerFromQuaternion(key.quaternion(), convention, order);
      return std::string(prefix) + order.name() + ":" +
             join({e.angles[0].degrees(), e.angles[1].degrees(), e.angles[2].degrees()});
    }
  }
  if (format.starts_with("scipy:")) {
    const auto [convention, order] = parseScipySequence(format.substr(6));
    const auto e = eulerFromQuaternion(key.quaternion(), convention, order);
    return "scipy:" + scipySequence(convention, order) + ":" + join({e.angles[0].degrees(), e.angles[1].degrees(), e.angles[2].degrees()});
  }
  throw InvalidInput("unknown format '" + std::string(format) +
                     "' (expected quat, matrix, axis-angle, euler:ORDER, fixed:ORDER or scipy:SEQ)");
}

std::vector<std::string> allRotationFormats() {
  std::vector<std::string> formats{"quat", "matrix", "axis-angle"};
  for (const auto& o : AxisOrder::all()) formats.push_back("euler:" + o.name());
  for (const auto& o : AxisOrder::all()) formats.push_back("fixed:" + o.name());
  return formats;
}

}  // namespace quatviz
