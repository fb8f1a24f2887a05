#pragma once
/// @file text_format.hpp
/// @brief Numbers and names as figures and captions print them: trimmed decimals, a true minus
/// sign, small numbers as m × 10ⁿ, sub- and superscript digits, lists of names.
#include <string>
#include <vector>

namespace quatviz {

/// A number with `decimals` decimals, trailing zeros trimmed ("0.5", "150"); -0 prints as 0 and
/// numbers from 10⁷ up in scientific notation.
std::string formatFixed(double value, int decimals);

/// formatFixed with a true minus sign (−), for text on figures.
std::string formatSigned(double value, int decimals);

/// 0.2213 (four decimals), or for a number below 10⁻³ two significant digits as "3.1 × 10⁻¹⁵"
/// (no-break spaces, so the product stays on one line).
std::string formatSmall(double value);
/// The value formatSmall's text shows.
double shownSmall(double value);

/// Subscript and superscript digits: 12 -> "₁₂", -3 -> "⁻³".
std::string subscript(int n);
std::string superscript(int n);

/// Names as a sentence lists them: "a", "a and b", "a, b and c".
std::string joinedNames(const std::vector<std::string>& names);

}  // namespace quatviz
