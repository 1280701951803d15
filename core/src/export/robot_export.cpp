#include "leggen/export/robot_export.h"

#include "export/export_writers.h"
#include "export/xml_text.h"
#include "leggen/common/error.h"
#include "leggen/common/version.h"
#include "leggen/io/atomic_file.h"

namespace leggen {

std::string toString(RobotFormat format) {
  switch (format) {
    case RobotFormat::Urdf: return "urdf";
    case RobotFormat::Sdf: return "sdf";
    case RobotFormat::Mjcf: return "mjcf";
  }
  return "?";
}

RobotFormat parseRobotFormat(const std::string& text) {
  for (const RobotFormat f : {RobotFormat::Urdf, RobotFormat::Sdf, RobotFormat::Mjcf})
    if (text == toString(f)) return f;
  throw InputError("unknown robot format '" + text + "' (use urdf, sdf or mjcf)");
}

std::string fileExtension(RobotFormat format) {
  switch (format) {
    case RobotFormat::Urdf: return ".urdf";
    case RobotFormat::Sdf: return ".sdf";
    case RobotFormat::Mjcf: return ".xml";
  }
  return "";
}

std::string detail::exportHeaderComment(const RobotTree& tree) {
  bool ankles = false;
  for (const ExportJoint& joint : tree.joints) ankles = ankles || joint.followsHipAndKnee;
  return "<!-- " + xmlEscape(tree.name) + ", written by LegGen Workbench " + versionString() +
         ".\n     Frame: x forward, y left, z up; base_link at the body centre, " +
         xmlNumber(tree.standingHeight) +
         " m above flat ground when standing.\n     Hinges turn about -y: a positive angle swings the foot "
         "forward." +
         (ankles ? "\n     An ankle keeps its paw parallel to the ground: ankle = -(hip + knee)." : "") +
         " -->\n";
}

std::string robotExportText(const RobotModel& model, RobotFormat format, const RobotExportOptions& options) {
  const RobotTree tree = robotTree(model);
  switch (format) {
    case RobotFormat::Urdf: return detail::urdfText(tree);
    case RobotFormat::Sdf: return detail::sdfText(tree);
    case RobotFormat::Mjcf: return detail::mjcfText(tree, options);
  }
  return "";
}

void exportRobot(const RobotModel& model, RobotFormat format, const RobotExportOptions& options,
                 const std::string& path) {
  writeFileAtomically(path, robotExportText(model, format, options));
}

}  // namespace leggen
