// Writing files so that a failure never leaves a half-written or clobbered file.
#pragma once

#include <string>

namespace leggen {

/// Writes `contents` to a temporary file beside `path`, flushes it to disk, then renames it over
/// `path` (atomic on POSIX). On any failure the temporary is removed, `path` is untouched, and an
/// exception naming the path and the reason is thrown: InputError where the place cannot take
/// the file (a read-only or missing folder), std::runtime_error where the machine failed (a full
/// disk, an I/O error).
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace leggen

namespace leggen {

/// Appends `contents` to `path` (created if missing) and flushes it to disk before returning.
/// Throws as writeFileAtomically does.
void appendFileDurably(const std::string& path, const std::string& contents);

}  // namespace leggen
