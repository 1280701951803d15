// The three writers behind robotExportText (leggen/export/robot_export.h), one file each.
#pragma once

#include <string>

#include "leggen/export/robot_export.h"
#include "leggen/export/robot_tree.h"

namespace leggen::detail {

std::string urdfText(const RobotTree& tree);
std::string sdfText(const RobotTree& tree);
std::string mjcfText(const RobotTree& tree, const RobotExportOptions& options);

/// The first lines of a file's comment: what wrote it and the frame.
std::string exportHeaderComment(const RobotTree& tree);

}  // namespace leggen::detail
