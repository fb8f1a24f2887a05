#pragma once
/// @file names.hpp
/// @brief Name <-> value tables: the one spelling of every choice the CLI, the scene files and
/// the window offer, and the one message for a name that is not in the list.

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "quatviz/errors.hpp"
#include "quatviz/number_text.hpp"

namespace quatviz {

template <typename T>
class NameTable {
 public:
  /// `what` names the choice in messages ("projection").
  NameTable(std::string what, std::initializer_list<std::pair<T, std::string>> entries)
      : what_(std::move(what)), entries_(entries) {}

  /// The value spelt `name`; throws InvalidInput "unknown WHAT 'NAME' (expected a, b or c)".
  T parse(std::string_view name) const {
    for (const auto& [value, spelling] : entries_) {
      if (name == spelling) return value;
    }
    throw InvalidInput("unknown " + what_ + " " + quoted(name) + " (expected " + spellings() + ")");
  }

  /// The spelling of `value` ("?" for a value not in the table).
  const std::string& name(T value) const {
    static const std::string unknown = "?";
    for (const auto& [v, spelling] : entries_) {
      if (v == value) return spelling;
    }
    return unknown;
  }

  /// Every value, in the table's (menu) order.
  std::vector<T> values() const {
    std::vector<T> out;
    for (const auto& e : entries_) out.push_back(e.first);
    return out;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.second);
    return out;
  }

  /// "a, b or c".
  std::string spellings() const {
    std::string list;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      list += (i == 0 ? "" : i + 1 == entries_.size() ? " or " : ", ") + entries_[i].second;
    }
    return list;
  }

  const std::string& what() const { return what_; }

 private:
  std::string what_;
  std::vector<std::pair<T, std::string>> entries_;
};

}  // namespace quatviz
