// Co-design ranges in the robot file: the dimensions a file may vary, the robot a genome's design
// genes describe (masses by the declared rule, hips kept on the body), and the file's rules.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "leggen/robot/robot_design.h"
#include "leggen/robot/robot_model.h"
#include "paper_robot_json.h"
#include "test_support.h"

namespace leggen {
namespace {

using ::testing::HasSubstr;
using testing::inputErrorOf;
using testing::repoPath;
using Json = nlohmann::ordered_json;

using testing::paperRobotJson;

Json withDesign(Json robot, const std::string& masses, const std::vector<Json>& ranges) {
  Json list = Json::array();
  for (const Json& r : ranges) list.push_back(r);
  robot["design"] = {{"masses", masses}, {"ranges", list}};
  return robot;
}

Json range(const std::string& dimension, double lo, double hi) {
  return {{"dimension", dimension}, {"range", {lo, hi}}};
}

std::string errorFor(const Json& robot) {
  return inputErrorOf([&] { parseRobot(robot.dump(), "robots/x.json"); });
}

TEST(RobotDesignTest, DimensionsOfTheRobotInGeneOrder) {
  const RobotSpec tetra = loadRobot(repoPath("robots/tetra_l3j.json")).spec();
  std::vector<std::string> keys;
  for (const DesignDimension& d : designDimensions(tetra)) keys.push_back(d.key);
  // body 3, two pairs' attach_x, attach_y, thigh 3, shin 3, paw 3, two motor limits.
  EXPECT_EQ(keys, (std::vector<std::string>{
                      "body.size.x", "body.size.y", "body.size.z", "legs.attach_x[0]", "legs.attach_x[1]",
                      "legs.attach_y", "legs.thigh.size.x", "legs.thigh.size.y", "legs.thigh.size.z",
                      "legs.shin.size.x", "legs.shin.size.y", "legs.shin.size.z", "legs.paw.size.x",
                      "legs.paw.size.y", "legs.paw.size.z", "motors.max_torque", "motors.max_speed"}));
  // No paw, no paw dimensions; three pairs, three attach_x.
  const RobotSpec hexa2 = loadRobot(repoPath("robots/hexa_l2j.json")).spec();
  EXPECT_EQ(designDimensions(hexa2).size(), 17u - 3u + 1u);
  EXPECT_EQ(dimensionValue(tetra, "legs.thigh.size.y"), 0.15);
  EXPECT_EQ(dimensionValue(tetra, "legs.attach_x[1]"), -0.175);
  EXPECT_THAT(inputErrorOf([&] { dimensionValue(tetra, "legs.femur"); }), HasSubstr("no such dimension"));
}

TEST(RobotDesignTest, DensityRuleScalesMassesWithVolumeAndHipsStayOnTheBody) {
  const Json file = withDesign(paperRobotJson("tetra_l3j"), "density",
                               {range("motors.max_torque", 8, 16), range("legs.thigh.size.y", 0.09, 0.21),
                                range("body.size.x", 0.27, 0.63)});
  const RobotModel model = parseRobot(file.dump(), "robots/x.json");
  // Gene order is the dimensions' order, not the file's.
  const std::vector<DesignRange> ranges = orderedDesignRanges(model.spec());
  ASSERT_EQ(ranges.size(), 3u);
  EXPECT_EQ(ranges[0].dimension, "body.size.x");
  EXPECT_EQ(ranges[1].dimension, "legs.thigh.size.y");
  EXPECT_EQ(ranges[2].dimension, "motors.max_torque");

  const RobotSpec d = designedRobot(model.spec(), std::vector<double>{0.54, 0.21, 10.0});
  EXPECT_FALSE(hasDesign(d));
  EXPECT_EQ(d.body.size[0], 0.54);
  EXPECT_EQ(d.legs.thigh.size[1], 0.21);
  EXPECT_EQ(d.motors.maxTorque, 10.0);
  // Masses: 4 kg × 0.54 / 0.45 and 0.6 kg × 0.21 / 0.15; shin and paw keep theirs.
  EXPECT_NEAR(d.body.mass, 4.8, 1e-12);
  EXPECT_NEAR(d.legs.thigh.mass, 0.84, 1e-12);
  EXPECT_EQ(d.legs.shin.mass, 0.6);
  EXPECT_EQ(d.legs.paw.mass, 0.2);
  // Hips keep their place as a fraction of the body's length: ±0.175 × 0.54 / 0.45.
  EXPECT_NEAR(d.legs.attachX[0], 0.21, 1e-12);
  EXPECT_NEAR(d.legs.attachX[1], -0.21, 1e-12);
  EXPECT_NO_THROW(buildRobotModel(d, "designed"));
}

TEST(RobotDesignTest, FixedRuleKeepsEveryMass) {
  const Json file = withDesign(paperRobotJson("tetra_l3j"), "fixed",
                               {range("legs.shin.size.y", 0.1, 0.2), range("body.size.z", 0.2, 0.3)});
  const RobotModel model = parseRobot(file.dump(), "robots/x.json");
  const auto [smallest, largest] = designExtremes(model.spec());
  EXPECT_EQ(smallest.legs.shin.size[1], 0.1);
  EXPECT_EQ(smallest.body.size[2], 0.2);
  EXPECT_EQ(largest.legs.shin.size[1], 0.2);
  EXPECT_EQ(largest.body.size[2], 0.3);
  for (const RobotSpec& s : {smallest, largest}) {
    EXPECT_EQ(s.body.mass, 4.0);
    EXPECT_EQ(s.legs.shin.mass, 0.6);
  }
}

TEST(RobotDesignTest, TheFileRoundTripsAndAFixedRobotHasNoDesignSection) {
  const Json file = withDesign(paperRobotJson("tetra_l3j"), "fixed", {range("legs.attach_x[0]", 0.1, 0.2)});
  const RobotModel model = parseRobot(file.dump(), "robots/x.json");
  const Json again = Json::parse(robotToJsonText(model.spec()));
  EXPECT_EQ(again["design"], file["design"]);
  const RobotModel fixed = loadRobot(repoPath("robots/tetra_l3j.json"));
  EXPECT_FALSE(Json::parse(robotToJsonText(fixed.spec())).contains("design"));
}

TEST(RobotDesignTest, BadRangesAreNamed) {
  const Json tetra = paperRobotJson("tetra_l3j");
  EXPECT_THAT(errorFor(withDesign(tetra, "density", {range("legs.femur.size.y", 0.1, 0.2)})),
              HasSubstr("robots/x.json: design.ranges[0]: dimension \"legs.femur.size.y\": this robot has no "
                        "such dimension; it has body.size.x"));
  EXPECT_THAT(errorFor(withDesign(tetra, "density", {range("legs.thigh.size.y", 0.2, 0.1)})),
              HasSubstr("design.ranges[0]: range: min must be <= max, got [0.2, 0.1]"));
  EXPECT_THAT(errorFor(withDesign(tetra, "density", {range("legs.thigh.size.y", 0.16, 0.2)})),
              HasSubstr("design.ranges[0]: range: must hold the robot's own legs.thigh.size.y (0.15 m), got "
                        "[0.16, 0.2]"));
  EXPECT_THAT(
      errorFor(withDesign(tetra, "density",
                          {range("legs.thigh.size.y", 0.1, 0.2), range("legs.thigh.size.y", 0.1, 0.2)})),
      HasSubstr("design.ranges[1]: dimension \"legs.thigh.size.y\": listed twice"));
  EXPECT_THAT(errorFor(withDesign(tetra, "heavy", {range("legs.thigh.size.y", 0.1, 0.2)})),
              HasSubstr("design.masses"));
  // A hip range that leaves the shortest body (half length 0.15 m).
  EXPECT_THAT(
      errorFor(withDesign(tetra, "density",
                          {range("body.size.x", 0.3, 0.6), range("legs.attach_x[0]", 0.1, 0.2)})),
      HasSubstr("design: legs.attach_x[0] can reach 0.2 m, off the shortest body (half length 0.15 m)"));
  // Pairs that can swap places.
  EXPECT_THAT(
      errorFor(withDesign(tetra, "density",
                          {range("legs.attach_x[0]", -0.1, 0.2), range("legs.attach_x[1]", -0.2, 0.0)})),
      HasSubstr("legs.attach_x[1] can reach 0 m, not behind legs.attach_x[0] (from -0.1 m)"));
  // A field rule broken only by an extreme design.
  EXPECT_THAT(
      errorFor(withDesign(tetra, "density", {range("legs.thigh.size.y", 0.0001, 0.2)})),
      HasSubstr("legs.thigh.size[1]: in the smallest design: must be within [0.001, 10] m, got 0.0001"));
}

}  // namespace
}  // namespace leggen
