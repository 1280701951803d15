// Where the documentation (the docs/ folder of the sources: workbench.md, robot-file.md, ...)
// is: next to the program, in an installed share/doc/leggen, or in the source tree the program
// was built in (build/release/app/leggen is three levels under it).
#pragma once

#include <QString>

namespace leggen::ui {

/// The docs folder, looked for from `programDir` (default: the program's folder), or empty when
/// none is found.
QString documentationDirectory(const QString& programDir = {});

}  // namespace leggen::ui
