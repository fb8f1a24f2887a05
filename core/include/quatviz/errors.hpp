#pragma once
/// @file errors.hpp
/// @brief What quatviz throws. Every error's message is one line naming the bad part; the kind
/// says whose it is, and so the CLI's exit code:
///   InvalidInput  2  the input cannot give a correct answer (text, numbers, a file or path named)
///   IoError       3  reading or writing failed part-way (disk full, a device error)
///   Unavailable   4  the machine lacks what the task needs (no X display to render with)

#include <stdexcept>
#include <string>

namespace quatviz {

/// @brief The base of every error quatviz reports.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// @brief Input that cannot give a correct answer: a malformed ROT or scene, NaN, a zero
/// quaternion, an impossible matrix, a file that is missing or a path that cannot be written.
///
/// An error about one field of the input carries its path ("keys[1].rotation", "rbf.handles[2]",
/// "steps") apart from the problem, so that each front-end can name the field its own way (the
/// CLI's "--steps", Python's "steps", the window's table cell). what() is "SOURCE: FIELD: PROBLEM",
/// leaving out the parts that are empty.
class InvalidInput : public Error {
 public:
  /// An error whose message names its bad part in words.
  explicit InvalidInput(const std::string& message) : Error(message), problem_(message) {}
  /// An error about `field` of the input read from `source` (a file, "the edited scene").
  InvalidInput(std::string field, std::string problem, std::string source = {})
      : Error(join(source, field, problem)), field_(std::move(field)), problem_(std::move(problem)), source_(std::move(source)) {}

  /// The path of the bad field, empty when the error is not about one field.
  const std::string& field() const noexcept { return field_; }
  /// What is wrong, without the source and the field.
  const std::string& problem() const noexcept { return problem_; }
  /// What the input was read from, empty when the caller gave it directly.
  const std::string& source() const noexcept { return source_; }

  /// The same error one level down: field F of `parent` becomes "parent.F" ("parent[2]" for an
  /// index F = "[2]"); an error of no field becomes one about `parent`.
  InvalidInput within(const std::string& parent) const {
    const std::string path = field_.empty() ? parent : field_.front() == '[' ? parent + field_ : parent + "." + field_;
    return InvalidInput(path, problem_, source_);
  }
  /// The same error, read from `source`.
  InvalidInput from(const std::string& source) const { return InvalidInput(field_, problem_, source); }

 private:
  static std::string join(const std::string& source, const std::string& field, const std::string& problem) {
    std::string text = source.empty() ? "" : source + ": ";
    if (!field.empty()) text += field + ": ";
    return text + problem;
  }
  std::string field_, problem_, source_;
};

/// @brief A read or write that started but could not finish (disk full, I/O error).
class IoError : public Error {
 public:
  using Error::Error;
};

/// @brief Something the machine must provide is not there (an X display to render with).
class Unavailable : public Error {
 public:
  using Error::Error;
};

}  // namespace quatviz
