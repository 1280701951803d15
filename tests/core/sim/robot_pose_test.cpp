#include "leggen/sim/robot_pose.h"

#include <gtest/gtest.h>

#include "leggen/common/rng.h"
#include "leggen/control/genome_file.h"
#include "leggen/sim/walk.h"
#include "test_support.h"

namespace leggen {
namespace {

RobotModel robot(const std::string& name) { return loadRobot(testing::repoPath("robots/" + name + ".json")); }

// TetraL3J by hand from robots/tetra_l3j.json: legs 0.15 + 0.15 + 0.05 m below hips at y = 0, feet
// 1 mm above the ground, so the body centre is at 0.351 m and the front-left thigh, shin and paw
// centres at 0.351 − 0.075, 0.351 − 0.225 and 0.351 − 0.325 m, above x = 0.175 m; no rotation.
TEST(RobotPose, RestPoseOfTetraL3JMatchesItsDimensions) {
  const RobotModel model = robot("tetra_l3j");
  const std::vector<RobotPart> parts = robotParts(model);
  const std::vector<PartPose> pose = restPose(model);
  ASSERT_EQ(parts.size(), 1u + 4u * 3u);
  ASSERT_EQ(pose.size(), parts.size());
  EXPECT_EQ(parts[0].name, "body");
  EXPECT_EQ(parts[0].kind, PartKind::Body);
  EXPECT_EQ(parts[1].name, "FL thigh");
  EXPECT_EQ(parts[3].kind, PartKind::Paw);
  EXPECT_EQ(parts[3].leg, 0);
  EXPECT_DOUBLE_EQ(parts[3].size[2], 0.09);
  EXPECT_NEAR(pose[0].p_W[1], 0.351, 1e-12);
  const double expectedY[] = {0.276, 0.126, 0.026};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(pose[1 + i].p_W[0], 0.175, 1e-12) << parts[1 + i].name;
    EXPECT_NEAR(pose[1 + i].p_W[1], expectedY[i], 1e-12) << parts[1 + i].name;
    EXPECT_NEAR(pose[1 + i].p_W[2], model.legs()[0].p_BHip[2], 1e-12) << parts[1 + i].name;
  }
  for (const PartPose& p : pose) EXPECT_NEAR(p.q_W[0], 1.0, 1e-12);
}

// A two-joint robot has no paws: body + 2 parts per leg.
TEST(RobotPose, HexaL2JHasNoPaws) {
  const std::vector<RobotPart> parts = robotParts(robot("hexa_l2j"));
  EXPECT_EQ(parts.size(), 1u + 6u * 2u);
  for (const RobotPart& p : parts) EXPECT_NE(p.kind, PartKind::Paw);
}

// The walk's samples carry every part's pose, and the body's agrees with the body fields.
TEST(RobotPose, WalkSamplesCarryEveryPart) {
  const RobotModel model = robot("tetra_l3j");
  Params params = defaultParams();
  params.walk.time = 0.5;
  Rng rng(3);
  const std::vector<double> genome =
      randomGenome(genomeLayout(GaitMethod::Angles, GaitPattern::Trot, model, params), rng);
  int samples = 0;
  WalkOptions options;
  options.onSample = [&](const WalkSample& s) {
    ASSERT_EQ(s.parts.size(), 13u);
    EXPECT_EQ(s.parts[0].p_W, s.p_WBody);
    EXPECT_EQ(s.parts[0].q_W, s.q_WBody);
    ++samples;
  };
  runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome, options);
  EXPECT_EQ(samples, 50);
}

}  // namespace
}  // namespace leggen
