// MJCF (MuJoCo): a ground plane and the robot standing on it at the walk's start height, a free
// body with a chain of hinged bodies per leg, explicit box inertias, and a position servo per
// joint. Parts touch the ground only (as in the walk: no self-collision).
#include <sstream>
#include <string>

#include "export/export_writers.h"
#include "export/xml_text.h"

namespace leggen::detail {
namespace {

void writeBody(std::ostringstream& x, const RobotTree& tree, int link, const std::string& indent) {
  const ExportLink& l = tree.links[link];
  const ExportVec half{l.size[0] / 2, l.size[1] / 2, l.size[2] / 2};
  x << indent << "<inertial pos=\"" << xmlVector(l.p_LBox) << "\" mass=\"" << xmlNumber(l.mass)
    << "\" diaginertia=\"" << xmlVector(l.inertia) << "\"/>\n"
    << indent << "<geom name=\"" << xmlEscape(l.name) << "\" pos=\"" << xmlVector(l.p_LBox) << "\" size=\""
    << xmlVector(half) << "\"/>\n";
  for (const ExportJoint& joint : tree.joints) {
    if (joint.parent != link) continue;
    x << indent << "<body name=\"" << xmlEscape(tree.links[joint.child].name) << "\" pos=\""
      << xmlVector(joint.p_PJoint) << "\">\n"
      << indent << "  <joint name=\"" << xmlEscape(joint.name) << "\" axis=\"" << xmlVector(joint.axis)
      << "\" range=\"" << xmlNumber(joint.lower) << " " << xmlNumber(joint.upper) << "\"/>\n";
    writeBody(x, tree, joint.child, indent + "  ");
    x << indent << "</body>\n";
  }
}

}  // namespace

std::string mjcfText(const RobotTree& tree, const RobotExportOptions& options) {
  std::ostringstream x;
  x << exportHeaderComment(tree) << "<mujoco model=\"" << xmlEscape(tree.name) << "\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "  <option timestep=\"" << xmlNumber(options.timeStep) << "\" gravity=\"0 0 "
    << xmlNumber(-options.gravity) << "\" integrator=\"implicit\"/>\n"
    << "  <default>\n"
    // Robot parts collide with the ground only: contype 1 / conaffinity 0 here, the reverse on
    // the ground. MuJoCo's default torsional and rolling friction with the robot's sliding μ.
    << "    <geom type=\"box\" contype=\"1\" conaffinity=\"0\" friction=\"" << xmlNumber(tree.friction)
    << " 0.005 0.0001\" rgba=\"0.55 0.6 0.68 1\"/>\n"
    << "    <joint type=\"hinge\" limited=\"true\"/>\n"
    << "  </default>\n"
    << "  <worldbody>\n"
    << "    <light pos=\"0 0 3\" dir=\"0 0 -1\" directional=\"true\"/>\n"
    << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\"1\" "
       "rgba=\"0.8 0.8 0.8 1\"/>\n"
    << "    <body name=\"" << xmlEscape(tree.links[0].name) << "\" pos=\"0 0 " << xmlNumber(tree.startHeight)
    << "\">\n"
    << "      <freejoint name=\"root\"/>\n";
  writeBody(x, tree, 0, "      ");
  x << "    </body>\n  </worldbody>\n  <actuator>\n";
  // A position servo, torque = kp ctrl − kp q − kv q̇ (gain kp; affine bias 0, −kp, −kv),
  // clamped to ± the motor's maximum torque; the implicit integrator takes the −kv q̇ term
  // implicitly, so a stiff kv stays stable.
  const std::string kp = xmlNumber(options.servoKp);
  for (const ExportJoint& joint : tree.joints)
    x << "    <general name=\"" << xmlEscape(joint.name) << "\" joint=\"" << xmlEscape(joint.name)
      << "\" gainprm=\"" << kp << "\" biastype=\"affine\" biasprm=\"0 -" << kp << " "
      << xmlNumber(-options.servoKv) << "\" ctrllimited=\"true\" ctrlrange=\"" << xmlNumber(joint.lower)
      << " " << xmlNumber(joint.upper) << "\" forcelimited=\"true\" forcerange=\"" << xmlNumber(-joint.effort)
      << " " << xmlNumber(joint.effort) << "\"/>\n";
  x << "  </actuator>\n</mujoco>\n";
  return x.str();
}

}  // namespace leggen::detail
