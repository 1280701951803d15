#include "leggen/sim/start_height.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "leggen/common/rng.h"
#include "leggen/control/genome_file.h"
#include "leggen/replay/scene_frame.h"
#include "leggen/sim/walk.h"
#include "test_support.h"

namespace leggen {
namespace {

RobotModel robot(const std::string& name) { return loadRobot(testing::repoPath("robots/" + name + ".json")); }
WorldSpec preset(const std::string& name) {
  return readWorldSpec(testing::repoPath("resources/worlds/" + name + ".json"));
}

// Where the walk itself puts the body: held in the air (WalkOptions::kHoldHeight above its start,
// which the world lifts as it lifts a walk on its feet), the first sample's height less the hold.
double walkedStartHeight(const RobotModel& model, const WorldSpec& world) {
  Params params = defaultParams();
  params.walk.time = 0.05;
  Rng rng(1);
  const std::vector<double> genome =
      randomGenome(genomeLayout(GaitMethod::Angles, GaitPattern::Trot, model, params), rng);
  WalkOptions options;
  options.world = &world;
  options.holdBodyInAir = true;
  std::optional<double> first;
  options.onSample = [&](const WalkSample& s) {
    if (!first) first = s.p_WBody[1];
  };
  runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome, options);
  return first.value_or(-1.0) - WalkOptions::kHoldHeight;
}

// TetraL3J (body 0.45 m long, paws 0.08 m) by hand: it stands 0.351 m high on the flat ground, and
// its footprint reaches x = ±(0.225 + 0.08) m. A 5° slope rises 0.305 · tan 5° under its front;
// a 2 cm step from x = 0.1 m lies under it; steps from x = 0.5 m (steps_2cm) do not.
TEST(StartHeight, TetraL3JByHand) {
  const RobotModel model = robot("tetra_l3j");
  EXPECT_DOUBLE_EQ(walkStartHeight(model, WorldSpec{}), 0.351);
  EXPECT_EQ(terrainUnderRobot(model, preset("flat")), 0.0);
  EXPECT_NEAR(walkStartHeight(model, preset("slope_up_5")),
              0.351 + 0.305 * std::tan(5.0 * std::numbers::pi / 180), 1e-12);
  EXPECT_NEAR(walkStartHeight(model, preset("slope_down_5")),
              0.351 + 0.305 * std::tan(5.0 * std::numbers::pi / 180), 1e-12);
  EXPECT_NEAR(walkStartHeight(model, preset("steps_2cm")), 0.351, 1e-12);
  WorldSpec near = preset("steps_2cm");
  near.features[0].startX = 0.1;
  EXPECT_NEAR(walkStartHeight(model, near), 0.371, 1e-12);
}

// The function places the robot where the walk does, for every paper robot on every preset.
class StartHeightPresetTest : public ::testing::TestWithParam<const char*> {};

TEST_P(StartHeightPresetTest, IsWhereTheWalkStartsTheRobot) {
  const WorldSpec world = preset(GetParam());
  for (const char* name : {"hexa_l3j", "hexa_l2j", "tetra_l3j", "tetra_l2j"}) {
    const RobotModel model = robot(name);
    EXPECT_NEAR(walkStartHeight(model, world), walkedStartHeight(model, world), 1e-4) << name;
    // The rest pose and the rest frame stand there too.
    const double lift = walkStartHeight(model, world) - walkStartHeight(model, WorldSpec{});
    const std::vector<PartPose> flat = restPose(model), on = restPose(model, world);
    const SceneFrame frame = restFrame(model, world);
    ASSERT_EQ(on.size(), flat.size());
    for (std::size_t i = 0; i < on.size(); ++i) {
      EXPECT_NEAR(on[i].p_W[1], flat[i].p_W[1] + lift, 1e-12) << name << " part " << i;
      EXPECT_EQ(frame.parts[i].p_W, on[i].p_W) << name << " part " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, StartHeightPresetTest,
                         ::testing::Values("flat", "slope_up_5", "slope_down_5", "steps_2cm", "rough_1cm",
                                           "obstacles", "low_friction_patch"));

}  // namespace
}  // namespace leggen
