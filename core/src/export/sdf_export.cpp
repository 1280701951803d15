// SDF 1.9 (Gazebo): the model stands on flat ground where it is put (its pose lifts base_link to
// the walk's start height); link poses are in the model frame, each joint at its child link's
// origin; friction in each collision's surface (ODE's mu and mu2, as Gazebo simulates it).
#include <sstream>
#include <vector>

#include "export/export_writers.h"
#include "export/xml_text.h"

namespace leggen::detail {
namespace {

void writeGeometry(std::ostringstream& x, const ExportLink& link) {
  x << "        <pose>" << xmlVector(link.p_LBox) << " 0 0 0</pose>\n"
    << "        <geometry><box><size>" << xmlVector(link.size) << "</size></box></geometry>\n";
}

}  // namespace

std::string sdfText(const RobotTree& tree) {
  // Each link's frame in the model frame: its joint's offset added down the chain.
  std::vector<ExportVec> p_MLink(tree.links.size(), ExportVec{0.0, 0.0, 0.0});
  for (const ExportJoint& joint : tree.joints)
    for (int k = 0; k < 3; ++k) p_MLink[joint.child][k] = p_MLink[joint.parent][k] + joint.p_PJoint[k];

  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
    << exportHeaderComment(tree) << "<sdf version=\"1.9\">\n"
    << "  <model name=\"" << xmlEscape(tree.name) << "\">\n"
    << "    <pose>0 0 " << xmlNumber(tree.startHeight) << " 0 0 0</pose>\n";
  for (std::size_t i = 0; i < tree.links.size(); ++i) {
    const ExportLink& link = tree.links[i];
    const std::string name = xmlEscape(link.name);
    x << "    <link name=\"" << name << "\">\n"
      << "      <pose>" << xmlVector(p_MLink[i]) << " 0 0 0</pose>\n"
      << "      <inertial>\n"
      << "        <pose>" << xmlVector(link.p_LBox) << " 0 0 0</pose>\n"
      << "        <mass>" << xmlNumber(link.mass) << "</mass>\n"
      << "        <inertia><ixx>" << xmlNumber(link.inertia[0]) << "</ixx><ixy>0</ixy><ixz>0</ixz><iyy>"
      << xmlNumber(link.inertia[1]) << "</iyy><iyz>0</iyz><izz>" << xmlNumber(link.inertia[2])
      << "</izz></inertia>\n"
      << "      </inertial>\n"
      << "      <collision name=\"" << name << "_collision\">\n";
    writeGeometry(x, link);
    x << "        <surface><friction><ode><mu>" << xmlNumber(tree.friction) << "</mu><mu2>"
      << xmlNumber(tree.friction) << "</mu2></ode></friction></surface>\n"
      << "      </collision>\n"
      << "      <visual name=\"" << name << "_visual\">\n";
    writeGeometry(x, link);
    x << "        <material><diffuse>0.55 0.6 0.68 1</diffuse></material>\n"
      << "      </visual>\n"
      << "    </link>\n";
  }
  for (const ExportJoint& joint : tree.joints) {
    x << "    <joint name=\"" << xmlEscape(joint.name) << "\" type=\"revolute\">\n"
      << "      <parent>" << xmlEscape(tree.links[joint.parent].name) << "</parent>\n"
      << "      <child>" << xmlEscape(tree.links[joint.child].name) << "</child>\n"
      << "      <axis>\n"
      << "        <xyz>" << xmlVector(joint.axis) << "</xyz>\n"
      << "        <limit><lower>" << xmlNumber(joint.lower) << "</lower><upper>" << xmlNumber(joint.upper)
      << "</upper><effort>" << xmlNumber(joint.effort) << "</effort><velocity>" << xmlNumber(joint.velocity)
      << "</velocity></limit>\n"
      << "      </axis>\n"
      << "    </joint>\n";
  }
  x << "  </model>\n</sdf>\n";
  return x.str();
}

}  // namespace leggen::detail
