#pragma once
/// @file number_text.hpp
/// @brief Numbers as text: parsed strictly, printed so that they read back exactly.

#include <string>
#include <string_view>
#include <vector>

namespace quatviz {

/// Parses a finite number (no NaN or infinity, one sign at most); `what` names it in the error
/// message. A number too small for a double reads as 0 (or the nearest subnormal), as in JSON.
double parseNumber(std::string_view text, const std::string& what);

/// The fields of `text` between `separator`s ("a,,b" -> {"a", "", "b"}; "" -> {""}).
std::vector<std::string> splitFields(std::string_view text, char separator);

/// Input echoed in a message: in single quotes, control characters escaped (\n), cut after 60
/// characters with the whole length said, so that every message stays one short line.
std::string quoted(std::string_view text);

/// A number in the fewest significant digits (15 to 17) that read back to the same double: 0.7,
/// 0.1 + 0.2 = 0.30000000000000004; -0 prints as 0.
std::string formatNumber(double value);

}  // namespace quatviz
