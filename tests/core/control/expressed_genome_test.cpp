// Co-design genomes: the design genes in front, the gait's metre genes as fractions of their range
// on the designed robot, and a walk of such a genome being the walk of the robot it designs.
#include "leggen/control/expressed_genome.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "leggen/common/rng.h"
#include "leggen/control/genome_file.h"
#include "leggen/robot/robot_design.h"
#include "leggen/sim/walk.h"
#include "test_support.h"

namespace leggen {
namespace {

using testing::repoPath;

// TetraL3J with its thigh and shin lengths as ranges, masses by density.
RobotModel designedTetra() {
  RobotSpec spec = loadRobot(repoPath("robots/tetra_l3j.json")).spec();
  spec.design.masses = DesignMasses::Density;
  spec.design.ranges = {{"legs.shin.size.y", {0.1, 0.2}}, {"legs.thigh.size.y", {0.09, 0.21}}};
  return buildRobotModel(spec, "designed tetra");
}

// The design genes (thigh 0.21 m, shin 0.1 m) built by hand: masses 0.6 kg × 0.21 / 0.15 and
// 0.6 kg × 0.1 / 0.15 (to the last bit of the density rule's own product, so that two walks can
// be compared bit for bit).
RobotModel handBuiltTetra() {
  RobotSpec spec = loadRobot(repoPath("robots/tetra_l3j.json")).spec();
  spec.legs.thigh.size[1] = 0.21;
  spec.legs.shin.size[1] = 0.1;
  const RobotSpec designed = designedRobot(designedTetra().spec(), std::vector<double>{0.21, 0.1});
  EXPECT_NEAR(designed.legs.thigh.mass, 0.84, 1e-12);
  EXPECT_NEAR(designed.legs.shin.mass, 0.4, 1e-12);
  spec.legs.thigh.mass = designed.legs.thigh.mass;
  spec.legs.shin.mass = designed.legs.shin.mass;
  return buildRobotModel(spec, "hand-built tetra");
}

TEST(ExpressedGenomeTest, DesignGenesComeFirstAndMetreGenesBecomeFractions) {
  const Params params = defaultParams();
  const RobotModel model = designedTetra();
  const GenomeLayout layout = genomeLayout(GaitMethod::Ellipse, GaitPattern::Trot, model, params);
  const GenomeLayout plain = genomeLayout(GaitMethod::Ellipse, GaitPattern::Trot,
                                          loadRobot(repoPath("robots/tetra_l3j.json")), params);
  ASSERT_EQ(layout.size(), 2 + plain.size());
  // Gene order is the dimensions' order: thigh before shin.
  EXPECT_EQ(layout[0].name, "design.legs.thigh.size.y");
  EXPECT_EQ(layout[0].lo, 0.09);
  EXPECT_EQ(layout[0].hi, 0.21);
  EXPECT_EQ(layout[0].unit, "m");
  EXPECT_EQ(layout[1].name, "design.legs.shin.size.y");
  for (std::size_t i = 0; i < plain.size(); ++i) {
    const GeneInfo& g = layout[2 + i];
    EXPECT_EQ(g.name, plain[i].name);
    if (plain[i].unit == "m") {
      EXPECT_EQ(g.lo, 0.0) << g.name;
      EXPECT_EQ(g.hi, 1.0) << g.name;
      EXPECT_EQ(g.unit, "");
    } else {
      EXPECT_EQ(g.lo, plain[i].lo) << g.name;
      EXPECT_EQ(g.hi, plain[i].hi) << g.name;
    }
  }
  EXPECT_EQ(designGeneCount(model), 2u);
}

TEST(ExpressedGenomeTest, FractionsMapOntoTheDesignedRobotsBounds) {
  const Params params = defaultParams();
  const RobotModel model = designedTetra();
  const GenomeLayout layout = genomeLayout(GaitMethod::Ellipse, GaitPattern::Trot, model, params);
  const GenomeLayout hand = genomeLayout(GaitMethod::Ellipse, GaitPattern::Trot, handBuiltTetra(), params);
  for (double u : {0.0, 1.0}) {
    std::vector<double> genome{0.21, 0.1};
    for (std::size_t i = 2; i < layout.size(); ++i)
      genome.push_back(layout[i].unit.empty() && layout[i].hi == 1.0 ? u : layout[i].lo);
    const ExpressedGenome e = expressGenome(GaitMethod::Ellipse, GaitPattern::Trot, model, params, genome);
    ASSERT_TRUE(e.designed);
    EXPECT_EQ(e.designed->spec().legs.thigh.size[1], 0.21);
    EXPECT_NEAR(e.designed->spec().legs.thigh.mass, 0.84, 1e-12);
    ASSERT_EQ(e.gaitGenes.size(), hand.size());
    for (std::size_t i = 0; i < hand.size(); ++i) {
      if (hand[i].unit == "m")
        EXPECT_EQ(e.gaitGenes[i], u == 0.0 ? hand[i].lo : hand[i].hi) << hand[i].name;
      else
        EXPECT_EQ(e.gaitGenes[i], genome[2 + i]) << hand[i].name;
    }
  }
}

TEST(ExpressedGenomeTest, AWalkOfADesignGenomeIsTheWalkOfTheRobotItDesigns) {
  Params params = defaultParams();
  params.walk.time = 4.0;
  const RobotModel model = designedTetra();
  const RobotModel hand = handBuiltTetra();
  Rng rng(7);
  // Angles: the gait genes are the same numbers on both robots.
  std::vector<double> gait =
      randomGenome(genomeLayout(GaitMethod::Angles, GaitPattern::Trot, hand, params), rng);
  std::vector<double> genome{0.21, 0.1};
  genome.insert(genome.end(), gait.begin(), gait.end());
  const WalkResult designed = runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome);
  const WalkResult handWalk = runWalk(hand, params, GaitMethod::Angles, GaitPattern::Trot, gait);
  EXPECT_EQ(designed.outcome, handWalk.outcome);
  EXPECT_EQ(designed.distance, handWalk.distance);
  EXPECT_EQ(designed.instability, handWalk.instability);
  EXPECT_EQ(designed.fitness, handWalk.fitness);
  // A different design is a different walk.
  genome[0] = 0.09;
  EXPECT_NE(runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome).distance,
            designed.distance);
}

TEST(ExpressedGenomeTest, AFixedRobotsGenomeIsItsOwn) {
  const Params params = defaultParams();
  const RobotModel tetra = loadRobot(repoPath("robots/tetra_l3j.json"));
  Rng rng(3);
  const std::vector<double> genome =
      randomGenome(genomeLayout(GaitMethod::Locus, GaitPattern::Trot, tetra, params), rng);
  const ExpressedGenome e = expressGenome(GaitMethod::Locus, GaitPattern::Trot, tetra, params, genome);
  EXPECT_FALSE(e.designed);
  EXPECT_EQ(e.gaitGenes, genome);
  EXPECT_EQ(&e.robot(tetra), &tetra);
  EXPECT_EQ(designGeneCount(tetra), 0u);
}

TEST(ExpressedGenomeTest, ADesignGeneOutOfItsRangeIsRefused) {
  const Params params = defaultParams();
  const RobotModel model = designedTetra();
  Rng rng(1);
  std::vector<double> genome =
      randomGenome(genomeLayout(GaitMethod::Angles, GaitPattern::Trot, model, params), rng);
  genome[0] = 0.3;
  EXPECT_THAT(
      testing::inputErrorOf(
          [&] { expressGenome(GaitMethod::Angles, GaitPattern::Trot, model, params, genome); }),
      ::testing::HasSubstr("genome: design.legs.thigh.size.y: must be within [0.09, 0.21] m, got 0.3"));
}

}  // namespace
}  // namespace leggen
