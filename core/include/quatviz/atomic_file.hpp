#pragma once
/// @file atomic_file.hpp
/// @brief Writes that never leave a half-written file: content goes to a temporary file in the
/// target's directory and is renamed over the target only once complete and flushed.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace quatviz {

/// Calls `write` with a stream to a temporary file next to `path`, then renames it to `path`.
/// If `write` throws, the stream fails, or the directory is missing or unwritable, the temporary
/// file is removed, an existing `path` is left as it was, and InvalidInput (or the writer's own
/// exception) is thrown with a one-line message naming the file.
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

/// Checks now that writeFileAtomically(path, ...) could write there (a regular file or none, in a
/// folder it may create files in), so that a long job fails before its work, not after.
/// Throws InvalidInput (or IoError) with the message the write would give.
void checkWritable(const std::filesystem::path& path);

/// The same for a complete string.
void writeFileAtomically(const std::filesystem::path& path, const std::string& content);

}  // namespace quatviz
