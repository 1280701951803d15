// The robot as the exports see it (leggen/export/robot_tree.h): the export frame, box inertias
// worked out by hand, the legs' names and joint order, the chain's lengths; and the files'
// text: escaping, numbers, formats, atomic writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "leggen/common/error.h"
#include "leggen/export/joint_trajectory.h"
#include "leggen/export/robot_export.h"
#include "leggen/export/robot_tree.h"
#include "leggen/robot/robot_model.h"
#include "test_support.h"

namespace leggen {
namespace {

TEST(RobotTreeTest, OurAxesBecomeForwardLeftUp) {
  // x forward stays; our y (up) is z; our z (the robot's right) is −y (left).
  EXPECT_EQ(toExportFrame({1, 0, 0}), (ExportVec{1, 0, 0}));
  EXPECT_EQ(toExportFrame({0, 1, 0}), (ExportVec{0, 0, 1}));
  EXPECT_EQ(toExportFrame({0, 0, 1}), (ExportVec{0, -1, 0}));
}

TEST(RobotTreeTest, TheBodyIsABoxWithItsInertiaWorkedOutByHand) {
  // tetra_l3j's body: 0.45 × 0.15 × 0.25 m (x, height, width), 4 kg. In the export frame the
  // extents are 0.45 (x), 0.25 (y, width), 0.15 (z, height); I = m/12 (b² + c²).
  const RobotTree tree = robotTree(testing::paperRobot("tetra_l3j"));
  const ExportLink& body = tree.links.at(0);
  EXPECT_EQ(body.name, "base_link");
  EXPECT_EQ(body.size, (ExportVec{0.45, 0.25, 0.15}));
  EXPECT_EQ(body.mass, 4.0);
  EXPECT_NEAR(body.inertia[0], 4.0 / 12 * (0.25 * 0.25 + 0.15 * 0.15), 1e-15);  // 0.028333
  EXPECT_NEAR(body.inertia[1], 4.0 / 12 * (0.45 * 0.45 + 0.15 * 0.15), 1e-15);  // 0.075
  EXPECT_NEAR(body.inertia[2], 4.0 / 12 * (0.45 * 0.45 + 0.25 * 0.25), 1e-15);  // 0.088333
  EXPECT_FALSE(body.foot);
}

TEST(RobotTreeTest, JointsAreNamedAfterTheLegsInTheWalksOrder) {
  const RobotModel robot = testing::paperRobot("tetra_l3j");
  const std::vector<std::string> expected{"FL_hip", "FL_knee", "FL_ankle", "FR_hip", "FR_knee", "FR_ankle",
                                          "BL_hip", "BL_knee", "BL_ankle", "BR_hip", "BR_knee", "BR_ankle"};
  EXPECT_EQ(exportJointNames(robot), expected);
  const RobotTree tree = robotTree(robot);
  ASSERT_EQ(tree.joints.size(), expected.size());
  for (std::size_t j = 0; j < expected.size(); ++j) {
    EXPECT_EQ(tree.joints[j].name, expected[j]);
    EXPECT_EQ(tree.joints[j].axis, (ExportVec{0, -1, 0}));  // our +z
    EXPECT_EQ(tree.joints[j].effort, 12.0);
    EXPECT_EQ(tree.joints[j].velocity, 6.0);
    EXPECT_EQ(tree.joints[j].followsHipAndKnee, j % 3 == 2);
  }
  // The links each joint moves: FL_hip moves FL_thigh off the body; FL_knee FL_shin off FL_thigh.
  EXPECT_EQ(tree.links[tree.joints[0].parent].name, "base_link");
  EXPECT_EQ(tree.links[tree.joints[0].child].name, "FL_thigh");
  EXPECT_EQ(tree.links[tree.joints[1].parent].name, "FL_thigh");
  EXPECT_EQ(tree.links[tree.joints[1].child].name, "FL_shin");
  EXPECT_EQ(tree.links[tree.joints[2].child].name, "FL_paw");
  EXPECT_TRUE(tree.links[tree.joints[2].child].foot);
  // Limits in radians from the file's degrees: hip ±45°, knee −90°…15°.
  EXPECT_DOUBLE_EQ(tree.joints[0].lower, -M_PI / 4);
  EXPECT_DOUBLE_EQ(tree.joints[1].upper, 15 * M_PI / 180);
}

TEST(RobotTreeTest, TheFrontLeftHipIsForwardAndOnTheLeft) {
  // tetra_l3j: pairs at x ±0.175, legs at the body's sides (z ∓0.15 in our frame: left is −z).
  const RobotTree tree = robotTree(testing::paperRobot("tetra_l3j"));
  EXPECT_EQ(tree.joints[0].p_PJoint, (ExportVec{0.175, 0.15, 0.0}));    // FL
  EXPECT_EQ(tree.joints[3].p_PJoint, (ExportVec{0.175, -0.15, 0.0}));   // FR
  EXPECT_EQ(tree.joints[9].p_PJoint, (ExportVec{-0.175, -0.15, 0.0}));  // BR
}

TEST(RobotTreeTest, EachLegsChainReachesTheGroundAtTheStandingHeight) {
  for (const char* name : testing::kPaperRobots) {
    const RobotModel robot = testing::paperRobot(name);
    const RobotTree tree = robotTree(robot);
    double mass = 0.0;
    for (const ExportLink& link : tree.links) mass += link.mass;
    EXPECT_NEAR(mass, robot.totalMass(), 1e-12) << name;
    // Down one leg: the joints' offsets, then the foot box's lower face.
    double z = 0.0;
    int link = 0;
    for (const ExportJoint& joint : tree.joints) {
      if (joint.parent != link) continue;
      z += joint.p_PJoint[2];
      link = joint.child;
    }
    const ExportLink& foot = tree.links[static_cast<std::size_t>(link)];
    EXPECT_TRUE(foot.foot) << name;
    z += foot.p_LBox[2] - foot.size[2] / 2;
    EXPECT_NEAR(-z, robot.standingHeight(), 1e-12) << name;
    EXPECT_EQ(tree.standingHeight, robot.standingHeight()) << name;
    EXPECT_NEAR(tree.startHeight - tree.standingHeight, 0.001, 1e-12) << name;
  }
}

TEST(RobotExportTest, FormatsByNameAndAnUnknownOneListsThem) {
  EXPECT_EQ(parseRobotFormat("urdf"), RobotFormat::Urdf);
  EXPECT_EQ(parseRobotFormat("sdf"), RobotFormat::Sdf);
  EXPECT_EQ(parseRobotFormat("mjcf"), RobotFormat::Mjcf);
  EXPECT_EQ(testing::inputErrorOf([] { parseRobotFormat("URDF"); }),
            "unknown robot format 'URDF' (use urdf, sdf or mjcf)");
}

TEST(RobotExportTest, NamesAreEscapedAndNumbersExact) {
  RobotSpec spec = testing::paperRobot("tetra_l2j").spec();
  spec.name = "Rock & \"Roll\" <1>";
  spec.body.mass = 0.1;  // shortest exact text: 0.1, not 0.10000000000000001
  const RobotModel robot = buildRobotModel(spec, "test");
  for (const RobotFormat format : {RobotFormat::Urdf, RobotFormat::Sdf, RobotFormat::Mjcf}) {
    const std::string text = robotExportText(robot, format, {});
    EXPECT_NE(text.find("Rock &amp; &quot;Roll&quot; &lt;1&gt;"), std::string::npos) << toString(format);
    EXPECT_EQ(text.find("Rock & "), std::string::npos) << toString(format);
    EXPECT_EQ(text.find("-0 "), std::string::npos) << toString(format);
  }
  EXPECT_NE(robotExportText(robot, RobotFormat::Urdf, {}).find("<mass value=\"0.1\"/>"), std::string::npos);
  EXPECT_NE(robotExportText(robot, RobotFormat::Sdf, {}).find("<mass>0.1</mass>"), std::string::npos);
}

TEST(RobotExportTest, MjcfCarriesGravityTheStepAndTheServos) {
  const RobotModel robot = testing::paperRobot("tetra_l2j");
  RobotExportOptions options;
  options.gravity = 3.71;
  options.timeStep = 0.002;
  options.servoKp = 80;
  options.servoKv = 2;
  const std::string text = robotExportText(robot, RobotFormat::Mjcf, options);
  EXPECT_NE(text.find("<option timestep=\"0.002\" gravity=\"0 0 -3.71\""), std::string::npos);
  // torque = 80 (target − q) − 2 q̇, within ±12 N·m, the target within the hip's ±45°.
  EXPECT_NE(text.find("<general name=\"FL_hip\" joint=\"FL_hip\" gainprm=\"80\" biastype=\"affine\" "
                      "biasprm=\"0 -80 -2\" ctrllimited=\"true\" ctrlrange=\"-0.7853981633974483 "
                      "0.7853981633974483\" forcelimited=\"true\" forcerange=\"-12 12\"/>"),
            std::string::npos)
      << text;
  // No paws here: no ankle, and no word of one.
  EXPECT_EQ(text.find("ankle"), std::string::npos);
}

TEST(RobotExportTest, AFileInAMissingFolderIsAClearErrorAndWritesNothing) {
  const std::string dir = testing::freshDir("export_missing", testing::FreshDir::Absent);
  const std::string message = testing::inputErrorOf(
      [&] { exportRobot(testing::paperRobot("tetra_l2j"), RobotFormat::Sdf, {}, dir + "/robot.sdf"); });
  EXPECT_NE(message.find(dir + "/robot.sdf"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

// Three samples of a TetraL2J (8 joints) with angles chosen by hand: joint j at sample k is
// (k + 1) · (j + 1) / 10 rad at t = 0.5, 1.25 and 2 s.
TEST(JointTrajectoryTest, PointsCarryRosDurationsRadiansAndCentralDifferences) {
  const RobotModel robot = testing::paperRobot("tetra_l2j");
  TrajectoryRecorder recorder(robot, 0.0);
  const double times[] = {0.5, 1.25, 2.0};
  std::vector<double> joints(8);
  std::vector<int> touching(4, 0);
  std::vector<std::array<double, 3>> feet(4);
  std::vector<PartPose> parts;
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 8; ++j) joints[static_cast<std::size_t>(j)] = (k + 1) * (j + 1) / 10.0;
    recorder.record(WalkSample{times[k], {0, 0, 0}, {1, 0, 0, 0}, {0, 0, 0}, joints, touching, feet, parts});
  }
  const auto json = nlohmann::json::parse(jointTrajectoryJsonText(robot, recorder, 0.0));
  EXPECT_EQ(json["schema"], "leggen.joint_trajectory/1");
  EXPECT_EQ(json["robot"], "TetraL2J");
  EXPECT_TRUE(json["rate_hz"].is_null());
  EXPECT_EQ(json["joint_names"], nlohmann::json({"FL_hip", "FL_knee", "FR_hip", "FR_knee", "BL_hip",
                                                 "BL_knee", "BR_hip", "BR_knee"}));
  const auto& points = json["points"];
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[1]["time_s"], 1.25);
  EXPECT_EQ(points[1]["time_from_start"]["sec"], 1);
  EXPECT_EQ(points[1]["time_from_start"]["nanosec"], 250000000);
  EXPECT_EQ(points[0]["time_from_start"]["sec"], 0);
  EXPECT_EQ(points[0]["time_from_start"]["nanosec"], 500000000);
  EXPECT_EQ(points[2]["positions"][7].get<double>(), 3 * 8 / 10.0);
  // Joint 1 (FL_knee): 0.2, 0.4, 0.6 rad. Middle: (0.6 − 0.2) / 1.5 s; ends one-sided: 0.2 / 0.75.
  EXPECT_NEAR(points[1]["velocities"][1].get<double>(), 0.4 / 1.5, 1e-15);
  EXPECT_NEAR(points[0]["velocities"][1].get<double>(), 0.2 / 0.75, 1e-15);
  EXPECT_NEAR(points[2]["velocities"][1].get<double>(), 0.2 / 0.75, 1e-15);
}

}  // namespace
}  // namespace leggen
