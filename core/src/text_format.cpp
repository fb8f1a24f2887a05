#include "quatviz/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace quatviz {

std::string formatFixed(double value, int decimals) {
  char text[64];
  // Very large numbers in scientific notation, not hundreds of digits.
  if (std::isfinite(value) && std::abs(value) >= 1e7) {
    std::snprintf(text, sizeof text, "%.*e", std::max(decimals - 1, 2), value);
    return text;
  }
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string s = text;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string formatSigned(double value, int decimals) {
  const std::string s = formatFixed(value, decimals);
  return s[0] == '-' ? "−" + s.substr(1) : s;
}

namespace {

/// The exponent and the mantissa to one decimal of a non-zero finite number.
std::pair<int, double> decimalParts(double value) {
  int exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
  double mantissa = std::round(value / std::pow(10.0, exponent) * 10) / 10;
  if (std::abs(mantissa) >= 10) mantissa /= 10, ++exponent;
  return {exponent, mantissa};
}

}  // namespace

std::string formatSmall(double value) {
  if (value == 0 || !std::isfinite(value) || std::abs(value) >= 1e-3) return formatFixed(value, 4);
  const auto [exponent, mantissa] = decimalParts(value);
  return formatFixed(mantissa, 1) + "\u00a0×\u00a010" + superscript(exponent);
}

double shownSmall(double value) {
  if (value == 0 || !std::isfinite(value)) return value;
  if (std::abs(value) >= 1e-3) return std::round(value * 1e4) / 1e4;
  const auto [exponent, mantissa] = decimalParts(value);
  return mantissa * std::pow(10.0, exponent);
}

std::string subscript(int n) {
  static const char* digits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string s = n < 0 ? "₋" : "";
  for (char c : std::to_string(std::abs(n))) s += digits[c - '0'];
  return s;
}

std::string superscript(int n) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string s = n < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(n))) s += digits[c - '0'];
  return s;
}

std::string joinedNames(const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t k = 0; k < names.size(); ++k) list += (k == 0 ? "" : k + 1 == names.size() ? " and " : ", ") + names[k];
  return list;
}

}  // namespace quatviz
