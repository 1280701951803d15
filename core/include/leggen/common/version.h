#pragma once

namespace leggen {

/// The program's version, "major.minor.patch" (from the CMake project).
const char* versionString();

}  // namespace leggen
