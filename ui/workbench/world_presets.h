// The worlds that come with the program (resources/worlds/, docs/world-file.md): found where
// `leggen-cli --world NAME` finds them, in the installed data (<prefix>/share/leggen/resources/
// worlds beside <prefix>/bin) or in the source tree the program was built in.
#pragma once

#include <QString>

#include <vector>

namespace leggen::ui {

struct WorldPreset {
  QString name;   ///< the file's stem, as `--world NAME` takes it ("steps_2cm")
  QString title;  ///< the world's own name ("steps 2 cm")
  QString file;   ///< absolute path
};

/// The folder of the worlds that come with the program, found from `programDir` (default: this
/// program's folder); empty when there is none.
QString worldsDirectory(const QString& programDir = {});
/// The worlds there that read, flat first, then by name.
std::vector<WorldPreset> worldPresets(const QString& programDir = {});
/// What `leggen-cli evolve` takes for the world file `file`: its name when it is a preset, else
/// the path; empty for no file (the flat ground).
QString worldArgument(const QString& file, const QString& programDir = {});

}  // namespace leggen::ui
