#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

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

std::string errorFor(const Json& robot) {
  return inputErrorOf([&] { parseRobot(robot.dump(), "robots/x.json"); });
}

// The four paper robots (docs/method.md) with their dimensions.
TEST(RobotFileTest, PaperRobotsHaveTheSpecDimensions) {
  struct Expected {
    const char* file;
    int legs, joints;
    Vec3 body;
  } expected[] = {{"hexa_l3j", 6, 3, {0.80, 0.15, 0.30}},
                  {"tetra_l3j", 4, 3, {0.45, 0.15, 0.25}},
                  {"hexa_l2j", 6, 2, {0.80, 0.15, 0.30}},
                  {"tetra_l2j", 4, 2, {0.45, 0.15, 0.25}}};
  for (const Expected& e : expected) {
    SCOPED_TRACE(e.file);
    const RobotModel m = loadRobot(repoPath(std::string("robots/") + e.file + ".json"));
    EXPECT_EQ(m.legCount(), e.legs);
    EXPECT_EQ(m.jointsPerLeg(), e.joints);
    EXPECT_EQ(m.spec().body.size, e.body);
    EXPECT_EQ(m.spec().legs.thigh.size, (Vec3{0.05, 0.15, 0.05}));
    EXPECT_EQ(m.spec().legs.shin.size, (Vec3{0.05, 0.15, 0.05}));
    if (e.joints == 3) {
      EXPECT_EQ(m.spec().legs.paw.size, (Vec3{0.08, 0.05, 0.09}));
    }
  }
}

TEST(RobotFileTest, LegsAreNumberedFrontToBackLeftThenRight) {
  const RobotModel m = loadRobot(repoPath("robots/hexa_l3j.json"));
  const char* names[] = {"FL", "FR", "ML", "MR", "BL", "BR"};
  for (int l = 0; l < 6; ++l) {
    EXPECT_EQ(m.legs()[l].name, names[l]);
    EXPECT_EQ(m.legs()[l].mirror, l ^ 1);
    // Left is −z; the hip sits just outside the body: z = ±(0.30/2 + 0.05/2) = ±0.175 m.
    EXPECT_DOUBLE_EQ(m.legs()[l].p_BHip[2], l % 2 == 0 ? -0.175 : 0.175);
  }
  EXPECT_DOUBLE_EQ(m.legs()[0].p_BHip[0], 0.325);
  EXPECT_DOUBLE_EQ(m.legs()[5].p_BHip[0], -0.325);
  // Standing height: thigh 0.15 + shin 0.15 + paw 0.05 below the hip at the body centre.
  EXPECT_DOUBLE_EQ(m.standingHeight(), 0.35);
  EXPECT_DOUBLE_EQ(m.hipLimits().lo, -45.0 * std::numbers::pi / 180.0);
}

TEST(RobotFileTest, SaveAndLoadRoundTrips) {
  for (const char* name : testing::kPaperRobots) {
    SCOPED_TRACE(name);
    const RobotModel original = loadRobot(repoPath(std::string("robots/") + name + ".json"));
    const std::string path = ::testing::TempDir() + "/roundtrip_" + name + ".json";
    saveRobot(original.spec(), path);
    const RobotModel again = loadRobot(path);
    EXPECT_EQ(robotToJsonText(again.spec()), robotToJsonText(original.spec()));
    EXPECT_EQ(again.spec().legs.attachX, original.spec().legs.attachX);
    EXPECT_EQ(again.spec().legs.knee.limitsDeg, original.spec().legs.knee.limitsDeg);
    EXPECT_EQ(again.spec().legs.pawMode, original.spec().legs.pawMode);
    EXPECT_EQ(again.totalMass(), original.totalMass());
    std::filesystem::remove(path);
  }
}

TEST(RobotFileTest, NegativeSizeNamesFileFieldAndValue) {
  Json r = paperRobotJson("tetra_l3j");
  r["legs"]["thigh"]["size"][1] = -0.12;
  EXPECT_THAT(errorFor(r),
              HasSubstr("robots/x.json: legs.thigh.size[1]: must be within [0.001, 10] m, got -0.12"));
}

// A spec made in code (the workbench's form) meets the same field rules as a file: a mass of 0
// is refused with its field, before any body is built (ODE would only warn and go on).
TEST(RobotFileTest, ASpecMadeInCodeMeetsTheFileRules) {
  RobotSpec spec = readRobotSpec(testing::repoPath("robots/tetra_l3j.json"));
  spec.body.mass = 0.0;
  spec.legs.shin.size[0] = -0.05;
  try {
    buildRobotModel(spec, "form");
    FAIL() << "a mass of 0 was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.details().size(), 2u) << e.what();
    EXPECT_EQ(e.details()[0], (InputProblem{"form", "body.mass", "must be within [0.001, 10000] kg, got 0"}));
    EXPECT_EQ(e.details()[1],
              (InputProblem{"form", "legs.shin.size[0]", "must be within [0.001, 10] m, got -0.05"}));
  }
}

TEST(RobotFileTest, UnknownKeyIsRejected) {
  Json r = paperRobotJson("tetra_l3j");
  r["legs"]["femur_lenght"] = 0.2;
  EXPECT_THAT(errorFor(r), HasSubstr("robots/x.json: legs.femur_lenght: unknown field"));
}

TEST(RobotFileTest, MissingRequiredKeyIsRejected) {
  Json r = paperRobotJson("tetra_l3j");
  r["motors"].erase("max_torque");
  EXPECT_THAT(errorFor(r), HasSubstr("robots/x.json: motors.max_torque: missing required field"));
}

// Physical quantities have a range a real robot could have (docs/robot-file.md): a mass or a
// size of 1e300 is valid JSON and positive, and would overflow ODE's arithmetic.
TEST(RobotFileTest, QuantitiesBeyondARealRobotAreRejectedAtTheirField) {
  Json r = paperRobotJson("tetra_l3j");
  r["body"]["mass"] = 1e300;
  r["legs"]["thigh"]["size"][1] = 1e300;
  r["legs"]["paw"]["mass"] = 0.0005;
  r["motors"]["max_torque"] = 1e6;
  r["motors"]["max_speed"] = 1e4;
  r["materials"]["friction"] = 11;
  r["legs"]["attach_y"] = -20;
  const std::string message = errorFor(r);
  EXPECT_THAT(message, HasSubstr("body.mass: must be within [0.001, 10000] kg, got 1e+300"));
  EXPECT_THAT(message, HasSubstr("legs.thigh.size[1]: must be within [0.001, 10] m, got 1e+300"));
  EXPECT_THAT(message, HasSubstr("legs.paw.mass: must be within [0.001, 10000] kg, got 0.0005"));
  EXPECT_THAT(message, HasSubstr("motors.max_torque: must be within [0.001, 100000] N·m, got 1000000"));
  EXPECT_THAT(message, HasSubstr("motors.max_speed: must be within [0.001, 1000] rad/s, got 10000"));
  EXPECT_THAT(message, HasSubstr("materials.friction: must be within [0, 10], got 11"));
  EXPECT_THAT(message, HasSubstr("legs.attach_y: must be within [-10, 10] m, got -20"));
  // The bounds themselves are allowed.
  r = paperRobotJson("tetra_l3j");
  r["body"]["mass"] = 10000;
  r["legs"]["paw"]["mass"] = 0.001;
  r["motors"]["max_speed"] = 1000;
  r["materials"]["friction"] = 10;
  EXPECT_NO_THROW(parseRobot(r.dump(), "robots/x.json"));
}

TEST(RobotFileTest, WrongTypeIsRejected) {
  Json r = paperRobotJson("tetra_l3j");
  r["body"]["mass"] = "heavy";
  EXPECT_THAT(errorFor(r), HasSubstr("body.mass: must be a number, got a string"));
  r = paperRobotJson("tetra_l3j");
  r["legs"]["count"] = 4.5;
  EXPECT_THAT(errorFor(r), HasSubstr("legs.count: must be a whole number, got 4.5"));
  r = paperRobotJson("tetra_l3j");
  r["body"]["size"] = {0.4, 0.1};
  EXPECT_THAT(errorFor(r), HasSubstr("body.size: must be a list of 3 numbers, got 2"));
}

TEST(RobotFileTest, NonFiniteNumberIsRejected) {
  // JSON has no NaN or infinity literal; a number too large for a double is refused by the parser.
  const std::string text = paperRobotJson("tetra_l3j").dump();
  const std::size_t at = text.find("\"mass\":4.0");
  ASSERT_NE(at, std::string::npos) << text;
  const std::string bad = std::string(text).replace(at, 10, "\"mass\":1e999");
  EXPECT_THAT(inputErrorOf([&] { parseRobot(bad, "robots/x.json"); }),
              HasSubstr("robots/x.json: not valid JSON: number overflow parsing '1e999'"));
}

TEST(RobotFileTest, MinAboveMaxIsRejected) {
  Json r = paperRobotJson("tetra_l3j");
  r["legs"]["knee"]["limits_deg"] = {20, -30};
  EXPECT_THAT(errorFor(r),
              HasSubstr("robots/x.json: legs.knee.limits_deg: min must be <= max, got [20, -30]"));
}

TEST(RobotFileTest, ImpossibleLegCountsAreRejected) {
  for (int count : {3, 0, 10}) {
    SCOPED_TRACE(count);
    Json r = paperRobotJson("tetra_l3j");
    r["legs"]["count"] = count;
    EXPECT_THAT(errorFor(r), HasSubstr("legs.count: must be"));
  }
  Json r = paperRobotJson("tetra_l3j");
  r["legs"]["count"] = 6;  // but only two attach_x entries
  EXPECT_THAT(errorFor(r), HasSubstr("legs.attach_x: must list one x per pair of legs (3), got 2"));
}

TEST(RobotFileTest, PawFieldsOnlyWithParallelPaws) {
  Json r = paperRobotJson("tetra_l2j");
  r["legs"]["paw"] = {{"size", {0.08, 0.05, 0.09}}, {"mass", 0.2}};
  EXPECT_THAT(errorFor(r), HasSubstr("legs.paw: only allowed when legs.paw_mode is \"parallel\""));
  r = paperRobotJson("tetra_l3j");
  r["legs"].erase("ankle");
  EXPECT_THAT(errorFor(r), HasSubstr("legs.ankle: missing required field"));
}

TEST(RobotFileTest, EveryProblemIsReportedAtOnce) {
  Json r = paperRobotJson("hexa_l3j");
  r["body"]["mass"] = -1;
  r["materials"]["friction"] = "high";
  r["extra"] = true;
  const std::string message = errorFor(r);
  EXPECT_THAT(message, HasSubstr("body.mass: must be within [0.001, 10000] kg, got -1"));
  EXPECT_THAT(message, HasSubstr("materials.friction: must be a number"));
  EXPECT_THAT(message, HasSubstr("extra: unknown field"));
}

TEST(RobotFileTest, NotJsonAndMissingFilesAreReported) {
  EXPECT_THAT(inputErrorOf([] { parseRobot("{\"name\": ", "robots/x.json"); }),
              HasSubstr("robots/x.json: not valid JSON: parse error at line 1, column 10"));
  EXPECT_THAT(inputErrorOf([] { loadRobot("robots/does_not_exist.json"); }),
              HasSubstr("robots/does_not_exist.json: cannot open the file for reading"));
  EXPECT_THAT(inputErrorOf([] { parseRobot("[1, 2]", "robots/x.json"); }),
              HasSubstr("robots/x.json: (top level): must be an object, got a list"));
}

TEST(RobotFileTest, FailedSaveLeavesTheOldFileIntact) {
  const std::string dir = ::testing::TempDir() + "/leggen_save_test";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/robot.json";
  const RobotModel m = loadRobot(repoPath("robots/tetra_l3j.json"));
  saveRobot(m.spec(), path);
  const std::string before = robotToJsonText(m.spec());
  // A directory where the file should go cannot be renamed over: the save fails, the old file
  // (here: the directory) is untouched and no temporary file is left behind.
  const std::string blocked = dir + "/blocked.json";
  std::filesystem::create_directories(blocked + "/inside");
  EXPECT_THAT(inputErrorOf([&] { saveRobot(m.spec(), blocked); }), HasSubstr("cannot write"));
  EXPECT_TRUE(std::filesystem::is_directory(blocked + "/inside"));
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 2);  // robot.json and blocked.json: no temporary left
  EXPECT_EQ(testing::readFile(path), before);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace leggen
