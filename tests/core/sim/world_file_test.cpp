// World files (docs/world-file.md) are read strictly: every problem with the file and the field
// path, nothing half-loaded; what is written reads back the same; every preset loads.
#include <gtest/gtest.h>

#include <filesystem>

#include "leggen/sim/world_spec.h"
#include "test_support.h"

namespace leggen {
namespace {

std::string problemsOf(const std::string& text) {
  return testing::inputErrorOf([&] { parseWorld(text, "w.json"); });
}

TEST(WorldFileTest, EveryPresetLoadsAndOnlyTheFlatOneIsTheDefaultWorld) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::repoPath("resources/worlds"))) {
    const WorldSpec w = readWorldSpec(entry.path().string());
    EXPECT_EQ(isDefaultWorld(w), entry.path().stem() == "flat") << entry.path();
    // Flat ground, perturbed or not.
    EXPECT_EQ(isFlat(w), entry.path().stem() == "flat" || entry.path().stem() == "perturbed") << entry.path();
    ++count;
  }
  EXPECT_EQ(count, 9);
}

TEST(WorldFileTest, WhatIsWrittenReadsBackTheSame) {
  for (const auto& entry : std::filesystem::directory_iterator(testing::repoPath("resources/worlds"))) {
    const WorldSpec w = readWorldSpec(entry.path().string());
    const std::string text = worldToJsonText(w);
    EXPECT_EQ(worldToJsonText(parseWorld(text, "again")), text) << entry.path();
  }
  // A list of obstacle boxes (not scattered) round-trips too, with the ground's fields.
  const std::string listed = R"({"schema": "leggen.world/1", "name": "listed",
    "ground": {"kind": "rough", "amplitude": 0.02, "wavelength": 0.5, "seed": 4, "x": [-1, 5], "z": [-1, 1]},
    "features": [{"kind": "obstacles", "boxes": [{"at": [1, 0.2], "size": [0.1, 0.03, 0.2], "yaw_deg": 30}]}]})";
  const WorldSpec w = parseWorld(listed, "listed.json");
  ASSERT_EQ(w.features.size(), 1u);
  ASSERT_EQ(w.features[0].boxes.size(), 1u);
  EXPECT_EQ(w.features[0].boxes[0].yawDeg, 30.0);
  EXPECT_EQ(w.ground.seed, 4);
  EXPECT_EQ(worldToJsonText(parseWorld(worldToJsonText(w), "again")), worldToJsonText(w));
}

TEST(WorldFileTest, AFileWithoutGroundOrFeaturesIsFlat) {
  EXPECT_TRUE(isFlat(parseWorld(R"({"schema": "leggen.world/1", "name": "x"})", "w.json")));
}

TEST(WorldFileTest, EveryProblemIsReportedWithTheFileAndTheFieldPath) {
  const std::string message = problemsOf(R"({"schema": "leggen.world/1", "name": "bad",
    "ground": {"kind": "slope", "angle_deg": 75, "amplitude": 0.1},
    "features": [
      {"kind": "steps", "height": -0.02, "depth": 0.3, "start_x": 0.5},
      {"kind": "stairs"},
      {"kind": "obstacles", "size": [0.1, 0.02], "count": 0, "seed": 1, "x": [5, 1], "z": [-1, 1]},
      {"kind": "friction_patch", "x": [0, 1], "z": [0, 1], "friction": 0.3, "mu": 2}
    ]})");
  for (const char* expected : {
           "w.json: ground.angle_deg: must be within [-60, 60] deg, got 75",
           "w.json: ground.amplitude: unknown field",
           "w.json: features[0].height: must be within [0.001, 0.5] m, got -0.02",
           "w.json: features[0].count: missing required field",
           "w.json: features[1].kind: must be one of steps, obstacles, friction_patch; got \"stairs\"",
           "w.json: features[2].size: must be a list of 3 numbers, got 2",
           "w.json: features[2].count: must be within [1, 10000], got 0",
           "w.json: features[3].mu: unknown field",
       })
    EXPECT_NE(message.find(expected), std::string::npos) << expected << "\nin:\n" << message;
}

TEST(WorldFileTest, ChecksAcrossFieldsOnceTheFieldsAreRight) {
  EXPECT_NE(problemsOf(R"({"schema": "leggen.world/1", "name": "x", "features": [
      {"kind": "friction_patch", "x": [5, 1], "z": [0, 1], "friction": 0.3}]})")
                .find("w.json: features[0].x: must be [from, to] with from < to, got [5, 1]"),
            std::string::npos);
  EXPECT_NE(problemsOf(R"({"schema": "leggen.world/1", "name": "x", "features": [
      {"kind": "obstacles", "boxes": []}]})")
                .find("w.json: features[0].boxes: must list at least one box"),
            std::string::npos);
  // Scattered and listed at once: the scattering's fields are not fields of a list.
  EXPECT_NE(problemsOf(R"({"schema": "leggen.world/1", "name": "x", "features": [
      {"kind": "obstacles", "count": 3, "boxes": [{"at": [1, 0], "size": [0.1, 0.1, 0.1]}]}]})")
                .find("w.json: features[0].count: unknown field"),
            std::string::npos);
  // 0.01 m wavelength over 1000 m × 10 m: 4e5 × 4e3 heights.
  EXPECT_NE(problemsOf(R"({"schema": "leggen.world/1", "name": "x", "ground": {"kind": "rough",
      "amplitude": 0.01, "wavelength": 0.01, "seed": 1, "x": [-500, 500], "z": [-5, 5]}})")
                .find("w.json: ground: the rough region holds"),
            std::string::npos);
  EXPECT_NE(problemsOf(R"({"schema": "leggen.robot/1", "name": "x"})")
                .find("w.json: schema: must be \"leggen.world/1\", got \"leggen.robot/1\""),
            std::string::npos);
  EXPECT_NE(problemsOf(R"({"name": "x"})").find("w.json: schema: missing required field"), std::string::npos);
}

TEST(WorldFileTest, AWorldMadeInCodeIsCheckedByTheSameRules) {
  WorldSpec w;
  w.name = "code";
  w.ground.kind = GroundKind::Slope;
  w.ground.angleDeg = 90;
  EXPECT_NE(testing::inputErrorOf([&] {
              checkWorld(w, "made");
            }).find("made: ground.angle_deg: must be within [-60, 60] deg, got 90"),
            std::string::npos);
  w.ground.angleDeg = 5;
  EXPECT_NO_THROW(checkWorld(w, "made"));
}

TEST(WorldFileTest, SavingWritesTheFileAtomically) {
  const std::string dir = testing::freshDir("world_file_save", testing::FreshDir::Empty);
  const WorldSpec w = readWorldSpec(testing::repoPath("resources/worlds/obstacles.json"));
  saveWorld(w, dir + "/o.json");
  EXPECT_EQ(testing::readFile(dir + "/o.json"), worldToJsonText(w));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()),
            1);
}

}  // namespace
}  // namespace leggen
