// The exports read by the real tools: check_urdf parses every robot's URDF into the tree of its
// legs; libsdformat (sdf_check) loads every robot's SDF with no error and reads back its links,
// joints, masses, axes, limits and heights as the robot file gives them.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "leggen/export/robot_export.h"
#include "leggen/robot/robot_model.h"
#include "shell_run.h"
#include "test_support.h"

namespace leggen {
namespace {

std::string exported(const RobotModel& robot, RobotFormat format) {
  const std::string path =
      testing::freshDir("export_tools_" + toString(format) + "_" + robot.name(), testing::FreshDir::Empty) +
      "/" + robot.name() + fileExtension(format);
  exportRobot(robot, format, {}, path);
  return path;
}

class RobotExportToolsTest : public ::testing::TestWithParam<const char*> {};

#ifdef LEG_CHECK_URDF
TEST_P(RobotExportToolsTest, CheckUrdfParsesTheTreeOfTheLegs) {
  const RobotModel robot = testing::paperRobot(GetParam());
  const testing::ShellRun run =
      testing::runInShell(std::string(LEG_CHECK_URDF) + " " + exported(robot, RobotFormat::Urdf));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("Successfully Parsed XML"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("robot name is: " + robot.name()), std::string::npos) << run.output;
  // The body carries every leg; each leg is a chain thigh → shin (→ paw).
  EXPECT_NE(run.output.find("root Link: base_link has " + std::to_string(robot.legCount()) + " child(ren)"),
            std::string::npos)
      << run.output;
  for (const LegModel& leg : robot.legs()) {
    EXPECT_NE(run.output.find(leg.name + "_thigh\n"), std::string::npos) << leg.name;
    EXPECT_NE(run.output.find(leg.name + "_shin\n"), std::string::npos) << leg.name;
    EXPECT_EQ(run.output.find(leg.name + "_paw\n") != std::string::npos, robot.hasPaw()) << leg.name;
  }
}
#endif

#ifdef LEG_SDF_CHECK
TEST_P(RobotExportToolsTest, LibsdformatLoadsTheModelWithItsMassesJointsAndHeights) {
  const RobotModel robot = testing::paperRobot(GetParam());
  const testing::ShellRun run =
      testing::runInShell(std::string(LEG_SDF_CHECK) + " " + exported(robot, RobotFormat::Sdf));
  ASSERT_EQ(run.status, 0) << run.output;
  std::istringstream lines(run.output);
  std::string kind, name, word;
  std::map<std::string, double> linkZ, linkMass;
  int joints = 0;
  double totalMass = -1, modelZ = -1;
  long links = -1, jointCount = -1;
  while (lines >> kind >> name) {
    if (kind == "model") {
      EXPECT_EQ(name, robot.name());
      lines >> word >> links >> word >> jointCount >> word >> totalMass >> word >> modelZ;
    } else if (kind == "link") {
      lines >> word >> linkMass[name] >> word >> linkZ[name];
    } else if (kind == "joint") {
      std::string parent, child;
      double x, y, z, lower, upper, effort, velocity;
      lines >> word >> parent >> word >> child >> word >> x >> y >> z >> word >> lower >> word >> upper >>
          word >> effort >> word >> velocity;
      ++joints;
      // Every hinge turns about −y (our +z), within the file's limits, with the motor's bounds.
      EXPECT_EQ(x, 0.0);
      EXPECT_EQ(y, -1.0);
      EXPECT_EQ(z, 0.0);
      const JointLimits limits = name.ends_with("_hip")    ? robot.hipLimits()
                                 : name.ends_with("_knee") ? robot.kneeLimits()
                                                           : robot.ankleLimits();
      EXPECT_DOUBLE_EQ(lower, limits.lo) << name;
      EXPECT_DOUBLE_EQ(upper, limits.hi) << name;
      EXPECT_EQ(effort, robot.spec().motors.maxTorque);
      EXPECT_EQ(velocity, robot.spec().motors.maxSpeed);
    }
  }
  const long parts = 1 + robot.legCount() * robot.jointsPerLeg();
  EXPECT_EQ(links, parts);
  EXPECT_EQ(jointCount, parts - 1);
  EXPECT_EQ(joints, parts - 1);
  EXPECT_NEAR(totalMass, robot.totalMass(), 1e-12);
  EXPECT_EQ(linkMass["base_link"], robot.spec().body.mass);
  // Placed on flat ground: the model (and base_link with it) at the walk's start height, 1 mm of
  // clearance above the standing height; each joint below the one above it by the part's length.
  const std::string leg = robot.legs()[0].name;
  EXPECT_NEAR(modelZ, robot.standingHeight() + 0.001, 1e-12);
  EXPECT_EQ(linkZ["base_link"], 0.0);
  EXPECT_NEAR(linkZ[leg + "_thigh"], robot.spec().legs.attachY, 1e-12);
  EXPECT_NEAR(linkZ[leg + "_shin"], robot.spec().legs.attachY - robot.thighLength(), 1e-12);
  if (robot.hasPaw()) {
    EXPECT_NEAR(linkZ[leg + "_paw"], robot.spec().legs.attachY - robot.thighLength() - robot.shinLength(),
                1e-12);
  }
}
#endif

INSTANTIATE_TEST_SUITE_P(PaperRobots, RobotExportToolsTest, ::testing::ValuesIn(testing::kPaperRobots));

}  // namespace
}  // namespace leggen
