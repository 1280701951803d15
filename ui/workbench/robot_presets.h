// The four paper robots (docs/method.md), compiled into the program (resources/leggen.qrc) so the
// presets work wherever it runs; and where the robots/ folder of the repository is.
#pragma once

#include <QString>
#include <QStringList>

#include "leggen/robot/robot_spec.h"

namespace leggen::ui {

/// Preset names in menu order: HexaL3J, HexaL2J, TetraL3J, TetraL2J.
QStringList robotPresetNames();
/// The file name of a preset in robots/ ("tetra_l3j.json").
QString robotPresetFile(const QString& name);
/// The preset's spec (from the compiled-in copy). @throws InputError for an unknown name.
RobotSpec robotPreset(const QString& name);
/// The repository's robots/ folder found from the program's folder (build/<preset>/app/ →
/// ../../../robots, else searching upwards); empty if not found.
QString robotsDirectory();
/// The default robot, TetraL3J.
inline QString defaultRobotPreset() { return QStringLiteral("TetraL3J"); }

}  // namespace leggen::ui
