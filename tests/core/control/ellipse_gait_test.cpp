#include "control/ellipse_gait.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "control/leg_geometry.h"
#include "leggen/control/genome_file.h"
#include "leggen/sim/walk.h"
#include "test_support.h"
#include "walk_checks.h"

namespace leggen {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

RobotModel robot(const std::string& name) { return loadRobot(testing::repoPath("robots/" + name + ".json")); }

// 4 genes per pair of legs + period + stance: hexapods 3 × 4 + 2 = 14, quadrupeds 2 × 4 + 2 = 10,
// the same for both patterns.
TEST(EllipseGaitTest, LayoutSizeAndNames) {
  const Params params = defaultParams();
  const RobotModel hexa = robot("hexa_l3j");
  const GenomeLayout layout = genomeLayout(GaitMethod::Ellipse, GaitPattern::Trot, hexa, params);
  ASSERT_EQ(layout.size(), 14u);
  const char* names[] = {"F.cx",     "F.cy", "F.width", "F.height", "M.cx",     "M.cy",   "M.width",
                         "M.height", "B.cx", "B.cy",    "B.width",  "B.height", "period", "stance"};
  for (std::size_t i = 0; i < layout.size(); ++i) EXPECT_EQ(layout[i].name, names[i]);
  EXPECT_EQ(genomeLayout(GaitMethod::Ellipse, GaitPattern::Walk, hexa, params).size(), 14u);
  const GenomeLayout tetra = genomeLayout(GaitMethod::Ellipse, GaitPattern::Walk, robot("tetra_l2j"), params);
  ASSERT_EQ(tetra.size(), 10u);
  EXPECT_EQ(tetra[4].name, "B.cx");
  EXPECT_EQ(tetra[8].name, "period");
  EXPECT_EQ(tetra[9].name, "stance");
}

void expectBounds(const GeneInfo& g, double lo, double hi, const char* unit) {
  EXPECT_NEAR(g.lo, lo, 1e-9) << g.name;
  EXPECT_NEAR(g.hi, hi, 1e-9) << g.name;
  EXPECT_EQ(g.unit, unit) << g.name;
}

// The paper's layout: the whole reach of the paper legs (thigh and shin 0.15 m, hip ±45°, knee
// −90° to 15°, paw 0.05 m on the 3-joint legs). By hand: furthest back, the thigh 45° back and the
// shin level behind it, x = −(0.15 sin 45° + 0.15) = −0.25607 m; furthest forward, the thigh 45°
// forward and the shin 15° further, x = 0.15 sin 45° + 0.15 sin 60° = 0.23597 m; lowest, the leg
// straight down, y = −(0.30 + paw); highest, the shin folded back up to the hip's height,
// y = −paw. Width up to 0.49204 m, height up to 0.30 m; period 0.5 to 5 s, stance 0.05 to 0.95.
TEST(EllipseGaitTest, PaperLayoutSpansTheLegsWholeReach) {
  const Params params = defaultParams();
  ASSERT_EQ(params.gait.ellipseLayout, EllipseLayout::Paper);
  const double back = -(0.15 * std::sin(kPi / 4) + 0.15);
  const double front = 0.15 * std::sin(kPi / 4) + 0.15 * std::sin(kPi / 3);
  const GenomeLayout hexa = genomeLayout(GaitMethod::Ellipse, GaitPattern::Trot, robot("hexa_l3j"), params);
  for (int pair = 0; pair < 3; ++pair) {
    expectBounds(hexa[4 * pair + 0], back, front, "m");
    expectBounds(hexa[4 * pair + 1], -0.35, -0.05, "m");
    expectBounds(hexa[4 * pair + 2], 0.0, front - back, "m");
    expectBounds(hexa[4 * pair + 3], 0.0, 0.30, "m");
  }
  expectBounds(hexa[12], 0.5, 5.0, "s");
  expectBounds(hexa[13], 0.05, 0.95, "");
  const GenomeLayout tetra = genomeLayout(GaitMethod::Ellipse, GaitPattern::Walk, robot("tetra_l2j"), params);
  expectBounds(tetra[0], back, front, "m");
  expectBounds(tetra[1], -0.30, 0.0, "m");  // no paw
}

// The assisted layout, for the paper legs (ℓ = thigh + shin = 0.30 m, paw 0.05 m):
// cx ±0.1 ℓ = ±0.03 m, cy from −0.95 ℓ = −0.285 m to −0.85 ℓ = −0.255 m below the shin's end
// (0.05 m lower with a paw), width 0 to 0.5 ℓ = 0.15 m, height 0.02 ℓ = 0.006 m to
// 0.12 ℓ = 0.036 m, period 0.5 to 3 s, stance 0.5 to 0.9.
TEST(EllipseGaitTest, AssistedLayoutKeepsThePathsReachable) {
  Params params = defaultParams();
  params.gait.ellipseLayout = EllipseLayout::Assisted;
  const GenomeLayout layout = genomeLayout(GaitMethod::Ellipse, GaitPattern::Trot, robot("hexa_l3j"), params);
  // Exact to the nanometre (bounds are rounded to it).
  for (int pair = 0; pair < 3; ++pair) {
    EXPECT_EQ(layout[4 * pair + 0].lo, -0.03);
    EXPECT_EQ(layout[4 * pair + 0].hi, 0.03);
    EXPECT_EQ(layout[4 * pair + 1].lo, -0.335);
    EXPECT_EQ(layout[4 * pair + 1].hi, -0.305);
    EXPECT_EQ(layout[4 * pair + 2].lo, 0.0);
    EXPECT_EQ(layout[4 * pair + 2].hi, 0.15);
    EXPECT_EQ(layout[4 * pair + 3].lo, 0.006);
    EXPECT_EQ(layout[4 * pair + 3].hi, 0.036);
  }
  expectBounds(layout[12], 0.5, 3.0, "s");
  expectBounds(layout[13], 0.5, 0.9, "");
  const GenomeLayout tetra = genomeLayout(GaitMethod::Ellipse, GaitPattern::Walk, robot("tetra_l2j"), params);
  EXPECT_EQ(tetra[1].lo, -0.285);  // no paw
  EXPECT_EQ(tetra[1].hi, -0.255);
}

// Mirrored legs share their pair's path; offsets come from the pattern.
TEST(EllipseGaitTest, GenomeExpandsToEveryLeg) {
  const RobotModel tetra = robot("tetra_l2j");  // FL FR BL BR
  const std::vector<double> genome = {0.01, -0.27, 0.1, 0.02, -0.02, -0.26, 0.05, 0.03, 1.5, 0.7};
  const EllipseTable t = expandEllipseGenome(tetra, GaitPattern::Walk, genome);
  ASSERT_EQ(t.paths.size(), 4u);
  for (int l : {0, 1}) {
    EXPECT_EQ(t.paths[l].cx, 0.01);
    EXPECT_EQ(t.paths[l].cy, -0.27);
    EXPECT_EQ(t.paths[l].width, 0.1);
    EXPECT_EQ(t.paths[l].height, 0.02);
  }
  for (int l : {2, 3}) {
    EXPECT_EQ(t.paths[l].cx, -0.02);
    EXPECT_EQ(t.paths[l].cy, -0.26);
    EXPECT_EQ(t.paths[l].width, 0.05);
    EXPECT_EQ(t.paths[l].height, 0.03);
  }
  EXPECT_EQ(t.period, 1.5);
  EXPECT_EQ(t.stance, 0.7);
  EXPECT_EQ(t.offsets, (std::vector<double>{0.25, 0.75, 0.0, 0.5}));
  EXPECT_EQ(expandEllipseGenome(tetra, GaitPattern::Trot, genome).offsets,
            (std::vector<double>{0.0, 0.5, 0.5, 0.0}));
}

// Hand-computed points of the path cx = 0.01, cy = −0.27, w = 0.1, h = 0.03, β = 0.6.
TEST(EllipseGaitTest, PathPointsByHand) {
  const EllipsePath path{0.01, -0.27, 0.1, 0.03};
  auto expectPoint = [&](double phase, double x, double y) {
    const Eigen::Vector2d p = ellipsePathPoint(path, 0.6, phase);
    EXPECT_NEAR(p.x(), x, 1e-15) << "phase " << phase;
    EXPECT_NEAR(p.y(), y, 1e-15) << "phase " << phase;
  };
  expectPoint(0.0, 0.06, -0.27);     // stance starts at the front, cx + w/2
  expectPoint(0.3, 0.01, -0.27);     // halfway through the stance: the centre, on the ground line
  expectPoint(0.45, -0.015, -0.27);  // s = 0.75
  expectPoint(0.6, -0.04, -0.27);    // stance ends at the back, cx − w/2; the swing starts there
  // Swing, σ = (φ − 0.6) / 0.4: σ = 1/4 → angle π/4; σ = 1/2 → the top, (cx, cy + h).
  expectPoint(0.7, 0.01 - 0.05 * std::cos(kPi / 4), -0.27 + 0.03 * std::sin(kPi / 4));
  expectPoint(0.8, 0.01, -0.24);
  expectPoint(0.9, 0.01 + 0.05 * std::cos(kPi / 4), -0.27 + 0.03 * std::sin(kPi / 4));
  // Continuous at the end of the swing: back at the front.
  const Eigen::Vector2d end = ellipsePathPoint(path, 0.6, std::nextafter(1.0, 0.0));
  EXPECT_NEAR(end.x(), 0.06, 1e-12);
  EXPECT_NEAR(end.y(), -0.27, 1e-12);
}

// The path written out again from the documentation, for the comparison below.
Eigen::Vector2d closedFormPath(const EllipsePath& p, double stance, double t, double period, double offset) {
  double phase = t / period - offset;
  phase -= std::floor(phase);
  if (phase < stance) return {p.cx + p.width / 2 - p.width * phase / stance, p.cy};
  const double sigma = (phase - stance) / (1 - stance);
  return {p.cx - p.width / 2 * std::cos(kPi * sigma), p.cy + p.height * std::sin(kPi * sigma)};
}

struct Tracking {
  double worst = 0.0, mean = 0.0;   // m, |foot − path| after the first cycle
  double worstStanceOffLine = 0.0;  // m, |y − cy| during stance
  long stanceSamples = 0;
  double maxResidual = 0.0;  // m, the controller's IK residual
};

// Walks `genome` with the body held in the air and compares every endpoint (foot world position
// − body world position − p_BHip: the body does not rotate) with the closed-form path at the same
// time and phase, after one settling cycle.
Tracking trackInTheAir(const RobotModel& m, GaitPattern pattern, const std::vector<double>& genome,
                       const std::vector<double>& offsets, bool feedForward) {
  Params params = defaultParams();
  const EllipseTable table = expandEllipseGenome(m, pattern, genome);
  const double period = table.period;
  params.walk.time = 3.0 * period;
  EllipseController controller(table, makeLegGeometry(m), m.spec().motors.maxSpeed,
                               params.physics.controlPeriod, feedForward);
  Tracking out;
  long samples = 0;
  WalkOptions options;
  options.holdBodyInAir = true;
  options.onSample = [&](const WalkSample& s) {
    if (s.time < period) return;  // settling cycle
    for (int l = 0; l < m.legCount(); ++l) {
      const EllipsePath& path = table.paths[l];
      const Eigen::Vector2d p_HFoot(s.p_WEndpoint[l][0] - s.p_WBody[0] - m.legs()[l].p_BHip[0],
                                    s.p_WEndpoint[l][1] - s.p_WBody[1] - m.legs()[l].p_BHip[1]);
      const Eigen::Vector2d p_HPath = closedFormPath(path, table.stance, s.time, period, offsets[l]);
      const double error = (p_HFoot - p_HPath).norm();
      out.worst = std::max(out.worst, error);
      out.mean += error;
      ++samples;
      double phase = s.time / period - offsets[l];
      phase -= std::floor(phase);
      if (phase < table.stance) {
        out.worstStanceOffLine = std::max(out.worstStanceOffLine, std::abs(p_HFoot.y() - path.cy));
        ++out.stanceSamples;
      }
    }
  };
  const WalkResult r = runWalk(m, params, controller, options);
  EXPECT_EQ(r.outcome, WalkOutcome::Completed);
  out.mean /= static_cast<double>(samples);
  out.maxResidual = controller.maxResidual();
  return out;
}

// A reachable path for every pair (ℓ = 0.30 m): ground line 0.9 ℓ below the shin's end, where the
// leg reaches |x| <= 0.43 ℓ; |cx| + w/2 = 0.05 ℓ + 0.2 ℓ is inside, and the top of the swing,
// 0.8 ℓ below the hip, is below the 0.71 ℓ ceiling of a knee folded to −90°. A 1.5 s cycle with
// 60 % stance keeps every joint well below the motors' 6 rad/s.
std::vector<double> reachableGenome(const RobotModel& m) {
  const double l = 0.30, paw = m.pawHeight();
  std::vector<double> genome;
  for (int pair = 0; pair < m.legCount() / 2; ++pair) {
    genome.insert(genome.end(), {(pair % 2 == 0 ? 0.05 : -0.05) * l, -paw - 0.9 * l, 0.4 * l, 0.1 * l});
  }
  genome.insert(genome.end(), {1.5, 0.6});
  return genome;
}

// Tolerances. With perfect motors the feed-forward servo has no error once settled (it halves
// any error every control period, and the settling cycle has 150 of them); what remains comes
// from the ODE joints (the motors' finite torque at the velocity steps at the two corners of the
// path, the joints' compliance): 1 mm, 0.3 % of the leg, for a 2-joint leg. A 3-joint leg's
// endpoint is the bottom of the paw, which the walk's ankle servo keeps level without
// feed-forward: it lags the level angle −(hip + knee) by up to 2 Δ |d(hip + knee)/dt|, at most
// 2 × 0.01 s × 2 rad/s = 0.04 rad on this path, which moves the paw's bottom 0.05 m × 0.04 = 2 mm:
// 3 mm in all.
TEST(EllipseGaitTest, EndpointTracesItsEllipseWithTheBodyHeldInTheAir) {
  struct Case {
    const char* robot;
    GaitPattern pattern;
    std::vector<double> offsets;  // by hand, gait_pattern.h
    double tolerance;             // m
  };
  const Case cases[] = {
      {"tetra_l2j", GaitPattern::Walk, {0.25, 0.75, 0.0, 0.5}, 0.001},
      {"hexa_l3j", GaitPattern::Trot, {0.0, 0.5, 0.5, 0.0, 0.0, 0.5}, 0.003},
  };
  for (const Case& c : cases) {
    const RobotModel m = robot(c.robot);
    const Tracking with = trackInTheAir(m, c.pattern, reachableGenome(m), c.offsets, true);
    EXPECT_LT(with.maxResidual, 1e-6) << c.robot << ": the test path must be reachable";
    EXPECT_LT(with.worst, c.tolerance) << c.robot;
    EXPECT_LT(with.worstStanceOffLine, c.tolerance) << c.robot;
    EXPECT_GT(with.stanceSamples, 0);
    // Without the feed-forward term the servo lags behind the moving target.
    const Tracking without = trackInTheAir(m, c.pattern, reachableGenome(m), c.offsets, false);
    EXPECT_LT(with.mean, without.mean) << c.robot;
    std::printf(
        "[ figures  ] %s %s: Ellipse tracking error, feed-forward: worst %.5f m, mean "
        "%.5f m, stance off the ground line <= %.5f m; servo only: worst %.5f m, mean "
        "%.5f m\n",
        c.robot, toString(c.pattern).c_str(), with.worst, with.mean, with.worstStanceOffLine, without.worst,
        without.mean);
  }
}

// control() writes finite commands within the motors' speed whatever it reads, even NaN
// encoders, and whatever the time (a far-off t, a jump back).
TEST(EllipseGaitTest, CommandsStayFiniteAndWithinTheMotorSpeed) {
  const RobotModel m = robot("tetra_l3j");
  Rng rng(5);
  const std::vector<double> genome =
      randomGenome(genomeLayout(GaitMethod::Ellipse, GaitPattern::Walk, m, defaultParams()), rng);
  EllipseController c(expandEllipseGenome(m, GaitPattern::Walk, genome), makeLegGeometry(m), 6.0, 0.01);
  std::vector<double> q(8, 0.0), v(8, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double times[] = {0.0, 0.01, 0.02, 1e6, 3.0, 3.01};
  for (double t : times) {
    for (double& a : q) a = t == 3.0 ? nan : 2.0 * std::sin(t + a + 1.0);
    c.control(t, q, v);
    for (double x : v) {
      EXPECT_TRUE(std::isfinite(x)) << "t = " << t;
      EXPECT_LE(std::abs(x), 6.0) << "t = " << t;
    }
  }
}

TEST(EllipseGaitTest, BadGenomesAreRejected) {
  const RobotModel tetra = robot("tetra_l2j");
  const Params params = defaultParams();
  std::vector<double> genome = {0.0, -0.27, 0.1, 0.02, 0.0, -0.27, 0.1, 0.02, 1.0, 0.7};
  EXPECT_NO_THROW(makeGaitController(GaitMethod::Ellipse, GaitPattern::Walk, tetra, params, genome));
  genome[9] = 0.97;
  EXPECT_THAT(testing::inputErrorOf(
                  [&] { makeGaitController(GaitMethod::Ellipse, GaitPattern::Walk, tetra, params, genome); }),
              HasSubstr("genome: stance: must be within [0.05, 0.95], got 0.97"));
}

// A random Ellipse genome of the assisted layout walks its full 60 s (or until the fall rule
// stops it) without the physics blowing up, for 10 seeds, in the paper's combinations
// (experiments 09–12: trot for the hexapods, walk for the quadrupeds). The paper's layout reaches
// poses where ODE can blow up (every joint of a leg at its limit as a part strikes the ground:
// about 1 in 100 random genomes, docs/physics.md); such a walk must be stopped cleanly and score
// the failure fitness, as evolution then scores it.
struct Combination {
  const char* robot;
  GaitPattern pattern;
};

class EllipseRandomGenomeTest : public ::testing::TestWithParam<Combination> {};

TEST_P(EllipseRandomGenomeTest, TenSeedsWalkWithoutBlowingUp) {
  Params assisted = defaultParams();
  assisted.gait.ellipseLayout = EllipseLayout::Assisted;
  testing::expectRandomGenomesWalkSafely(robot(GetParam().robot), assisted, GaitMethod::Ellipse,
                                         GetParam().pattern, 10);
}

TEST_P(EllipseRandomGenomeTest, TenSeedsOfThePaperLayoutStopCleanly) {
  const int blownUp =
      testing::expectRandomGenomesWalkSafely(robot(GetParam().robot), defaultParams(), GaitMethod::Ellipse,
                                             GetParam().pattern, 10, testing::BlowUps::StoppedCleanly);
  EXPECT_LE(blownUp, 1);
}

INSTANTIATE_TEST_SUITE_P(PaperCombinations, EllipseRandomGenomeTest,
                         ::testing::Values(Combination{"hexa_l3j", GaitPattern::Trot},
                                           Combination{"hexa_l2j", GaitPattern::Trot},
                                           Combination{"tetra_l3j", GaitPattern::Walk},
                                           Combination{"tetra_l2j", GaitPattern::Walk}),
                         [](const ::testing::TestParamInfo<Combination>& info) {
                           return std::string(info.param.robot) + "_" + toString(info.param.pattern);
                         });

TEST(EllipseGaitTest, SameGenomeTwiceIsBitIdentical) {
  const RobotModel m = robot("tetra_l3j");
  Params params = defaultParams();
  params.walk.time = 20.0;
  Rng rng(7);
  const std::vector<double> genome =
      randomGenome(genomeLayout(GaitMethod::Ellipse, GaitPattern::Walk, m, params), rng);
  testing::expectWalksTwiceIdentically(m, params, GaitMethod::Ellipse, GaitPattern::Walk, genome);
}

}  // namespace
}  // namespace leggen
