// Writing files so that a failure never leaves a half-written or clobbered file.
#pragma once

#include <string>

namespace leggen {

/// Writes `contents` to a temporary file beside `path`, flushes it to disk, then renames it over
/// `path` (atomic on POSIX). On any failure the temporary is removed, `path` is untouched, and an
/// InputError naming the path and the reason is thrown.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace leggen

namespace leggen {

/// Appends `contents` to `path` (created if missing) and flushes it to disk before returning.
/// @throws InputError naming the path and the reason.
void appendFileDurably(const std::string& path, const std::string& contents);

}  // namespace leggen
