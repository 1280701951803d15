// URDF (ROS): links with inertial, visual and collision boxes, revolute joints with their
// limits, effort and velocity; friction in Gazebo's extension tags (URDF itself has none).
#include <sstream>

#include "export/export_writers.h"
#include "export/xml_text.h"

namespace leggen::detail {
namespace {

void writeBox(std::ostringstream& x, const char* element, const ExportLink& link) {
  x << "    <" << element << ">\n"
    << "      <origin xyz=\"" << xmlVector(link.p_LBox) << "\" rpy=\"0 0 0\"/>\n"
    << "      <geometry><box size=\"" << xmlVector(link.size) << "\"/></geometry>\n";
  if (std::string(element) == "visual") x << "      <material name=\"leggen_part\"/>\n";
  x << "    </" << element << ">\n";
}

}  // namespace

std::string urdfText(const RobotTree& tree) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
    << exportHeaderComment(tree) << "<robot name=\"" << xmlEscape(tree.name) << "\">\n"
    << "  <material name=\"leggen_part\"><color rgba=\"0.55 0.6 0.68 1\"/></material>\n";
  for (const ExportLink& link : tree.links) {
    x << "  <link name=\"" << xmlEscape(link.name) << "\">\n"
      << "    <inertial>\n"
      << "      <origin xyz=\"" << xmlVector(link.p_LBox) << "\" rpy=\"0 0 0\"/>\n"
      << "      <mass value=\"" << xmlNumber(link.mass) << "\"/>\n"
      << "      <inertia ixx=\"" << xmlNumber(link.inertia[0]) << "\" ixy=\"0\" ixz=\"0\" iyy=\""
      << xmlNumber(link.inertia[1]) << "\" iyz=\"0\" izz=\"" << xmlNumber(link.inertia[2]) << "\"/>\n"
      << "    </inertial>\n";
    writeBox(x, "visual", link);
    writeBox(x, "collision", link);
    x << "  </link>\n";
  }
  for (const ExportJoint& joint : tree.joints) {
    x << "  <joint name=\"" << xmlEscape(joint.name) << "\" type=\"revolute\">\n"
      << "    <parent link=\"" << xmlEscape(tree.links[joint.parent].name) << "\"/>\n"
      << "    <child link=\"" << xmlEscape(tree.links[joint.child].name) << "\"/>\n"
      << "    <origin xyz=\"" << xmlVector(joint.p_PJoint) << "\" rpy=\"0 0 0\"/>\n"
      << "    <axis xyz=\"" << xmlVector(joint.axis) << "\"/>\n"
      << "    <limit lower=\"" << xmlNumber(joint.lower) << "\" upper=\"" << xmlNumber(joint.upper)
      << "\" effort=\"" << xmlNumber(joint.effort) << "\" velocity=\"" << xmlNumber(joint.velocity)
      << "\"/>\n"
      << "  </joint>\n";
  }
  // Gazebo reads a link's friction from these; other URDF readers skip them.
  for (const ExportLink& link : tree.links)
    x << "  <gazebo reference=\"" << xmlEscape(link.name) << "\"><mu1>" << xmlNumber(tree.friction)
      << "</mu1><mu2>" << xmlNumber(tree.friction) << "</mu2></gazebo>\n";
  x << "</robot>\n";
  return x.str();
}

}  // namespace leggen::detail
