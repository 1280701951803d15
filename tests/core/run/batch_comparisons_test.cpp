// The batch report's comparisons (leggen/run/batch_report.h) on reports built in memory: which
// experiments are compared in which family, that the test is run on the champions' F of the
// first experiment against the second, and Holm's adjustment within each family. The statistics
// themselves are tested in tests/core/stats/; here every figure is worked out by hand from the
// exact null distribution of U.
//
// Exact two-sided p = 2 P(U <= u) for U = min(U1, U2). The number of the C(n1 + n2, n1)
// arrangements with U = u is the number of partitions of u into at most n1 parts of at most n2:
//   3 + 3 (20 arrangements):  u = 0, 1, 2, 3: 1, 1, 2, 3
//   5 + 3 (56 arrangements):  u = 0, 1, 2, 3, 4, 5: 1, 1, 2, 3, 4, 5
//   5 + 5 (252 arrangements): u = 0: 1
#include "leggen/common/error.h"
#include "leggen/run/batch_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "test_support.h"

namespace leggen {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

constexpr double kTight = 1e-12;

// An experiment whose runs' champions have fitness `f`; their distances are the same values
// negated and the other figures constant, so a comparison made on D would turn every sign and
// one on G or B would find nothing but ties.
ExperimentRecord experiment(const std::string& label, const std::string& robot, const std::string& method,
                            const std::vector<double>& f) {
  ExperimentRecord e;
  e.label = label;
  e.robot = robot;
  e.method = method;
  e.pattern = "trot";
  e.plannedRuns = static_cast<int>(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    RunRecord r;
    r.seed = i + 1;
    r.finished = true;
    r.fitness = f[i];
    r.distance = -f[i];
    r.instability = 1.0;
    r.contacts = 2.0;
    e.runs.push_back(r);
  }
  return e;
}

std::vector<std::string> familyNames(const std::vector<ComparisonFamily>& families) {
  std::vector<std::string> names;
  for (const ComparisonFamily& f : families) names.push_back(f.name);
  return names;
}

std::vector<std::pair<std::string, std::string>> pairsOf(const ComparisonFamily& family) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const PairwiseComparison& c : family.comparisons) pairs.emplace_back(c.name1, c.name2);
  return pairs;
}

using Pair = std::pair<std::string, std::string>;

// {1, 2, 3} against {4, 5, 6}: the first wins no pair, U1 = 0, U2 = 9, U = 0; exact two-sided
// p = 2 x 1/20 = 0.1; A = U1 / 9 = 0 and r = (U1 - U2) / 9 = -1 (r < 0: the first is smaller).
TEST(BatchComparisonsTest, TwoMethodsOfOneRobotAreComparedOnTheirChampionsF) {
  BatchReport report;
  report.experiments = {experiment("ga", "HexaL3J", "angles", {3, 1, 2}),
                        experiment("es", "HexaL3J", "ellipse", {6, 4, 5})};
  const std::vector<ComparisonFamily> families = compareExperiments(report, {});
  ASSERT_EQ(families.size(), 1u);
  EXPECT_EQ(families[0].name, "methods within HexaL3J");
  ASSERT_EQ(families[0].comparisons.size(), 1u);
  const PairwiseComparison& c = families[0].comparisons[0];
  EXPECT_EQ(c.name1, "ga");  // the experiment listed first
  EXPECT_EQ(c.name2, "es");
  EXPECT_EQ(c.test.n1, 3u);
  EXPECT_EQ(c.test.n2, 3u);
  EXPECT_EQ(c.test.u1, 0.0);
  EXPECT_EQ(c.test.u2, 9.0);
  EXPECT_EQ(c.test.u, 0.0);
  EXPECT_EQ(c.test.method, MannWhitneyMethod::Exact);
  EXPECT_NEAR(c.test.p, 0.1, kTight);
  EXPECT_EQ(c.test.probabilityOfSuperiority, 0.0);
  EXPECT_EQ(c.test.rankBiserial, -1.0);
  EXPECT_EQ(c.median1, 2.0);
  EXPECT_EQ(c.median2, 5.0);
  EXPECT_EQ(c.largerByMedian, LargerGroup::Second);
  EXPECT_EQ(c.pAdjusted, c.test.p);  // a family of one

  // Listed the other way round, the signs turn: U1 = 9, A = 1, r = +1; U and p stay.
  std::swap(report.experiments[0], report.experiments[1]);
  const PairwiseComparison swapped = compareExperiments(report, {})[0].comparisons[0];
  EXPECT_EQ(swapped.name1, "es");
  EXPECT_EQ(swapped.test.u1, 9.0);
  EXPECT_EQ(swapped.test.u, 0.0);
  EXPECT_NEAR(swapped.test.p, 0.1, kTight);
  EXPECT_EQ(swapped.test.probabilityOfSuperiority, 1.0);
  EXPECT_EQ(swapped.test.rankBiserial, 1.0);
  EXPECT_EQ(swapped.largerByMedian, LargerGroup::First);
}

// Six experiments: three methods of HexaL3J, TetraL3J with angles (3 runs), ellipse (1 run)
// and locus (none). Those with fewer than 2 runs are left out, so the pairs are
//   HA-HE, HA-HL, HE-HL: same robot, other method -> "methods within HexaL3J";
//   HA-TA:               same method, other robot -> "robots within angles";
//   HE-TA, HL-TA:        neither -> not compared.
// By hand (HA {1..5}, HE {6..10}, HL {2.5, 11, 12}, TA {-3, -2, -1}):
//   HA-HE  5+5  U1 = 0            U = 0  p = 2/252 = 1/126  A = 0     r = -1
//   HA-HL  5+3  U1 = 3 (3, 4, 5 beat 2.5), U2 = 12
//                                 U = 3  p = 2 x 7/56 = 1/4 A = 3/15  r = -9/15
//   HE-HL  5+3  U1 = 5 (each beats 2.5), U2 = 10
//                                 U = 5  p = 2 x 16/56 = 4/7 A = 5/15 r = -5/15
//   HA-TA  5+3  U1 = 15           U = 0  p = 2/56 = 1/28    A = 1     r = +1
// Holm within "methods within HexaL3J" (m = 3), sorted 1/126 < 1/4 < 4/7:
//   1/126 x 3 = 1/42;  max(1/42, 1/4 x 2) = 1/2;  max(1/2, 4/7 x 1) = 4/7.
// "robots within angles" is a family of one: its p stays 1/28.
BatchReport sixExperiments() {
  BatchReport report;
  report.dir = "batches/six";
  report.experiments = {experiment("HA", "HexaL3J", "angles", {1, 2, 3, 4, 5}),
                        experiment("HE", "HexaL3J", "ellipse", {6, 7, 8, 9, 10}),
                        experiment("HL", "HexaL3J", "locus", {2.5, 11, 12}),
                        experiment("TA", "TetraL3J", "angles", {-3, -2, -1}),
                        experiment("TE", "TetraL3J", "ellipse", {0.5}),
                        experiment("TL", "TetraL3J", "locus", {})};
  return report;
}

// An unfinished run's champion is the best so far, not a result: it stays out of the test.
// {1, 2, 3} against {4, 5} with a sixth run (F 0) still going: U = 0 over 10 arrangements, p =
// 2 x 1/10 = 0.2; with one finished run left the experiment is not compared at all.
TEST(BatchComparisonsTest, OnlyFinishedRunsAreCompared) {
  BatchReport report;
  report.experiments = {experiment("ga", "HexaL3J", "angles", {3, 1, 2}),
                        experiment("es", "HexaL3J", "ellipse", {4, 5, 0})};
  report.experiments[1].runs[2].finished = false;
  const PairwiseComparison c = compareExperiments(report, {})[0].comparisons[0];
  EXPECT_EQ(c.test.n1, 3u);
  EXPECT_EQ(c.test.n2, 2u);
  EXPECT_EQ(c.test.u, 0.0);
  EXPECT_NEAR(c.test.p, 0.2, kTight);
  EXPECT_EQ(c.median2, 4.5);
  report.experiments[1].runs[1].finished = false;
  EXPECT_THAT(compareExperiments(report, {}), IsEmpty());
  EXPECT_THROW(compareExperiments(report, {{"ga", "es"}}), InputError);
}

TEST(BatchComparisonsTest, MethodsWithinEachRobotAndRobotsWithinEachMethod) {
  const std::vector<ComparisonFamily> families = compareExperiments(sixExperiments(), {});
  ASSERT_THAT(familyNames(families), ElementsAre("methods within HexaL3J", "robots within angles"));
  EXPECT_THAT(pairsOf(families[0]), ElementsAre(Pair{"HA", "HE"}, Pair{"HA", "HL"}, Pair{"HE", "HL"}));
  EXPECT_THAT(pairsOf(families[1]), ElementsAre(Pair{"HA", "TA"}));

  const PairwiseComparison& haHe = families[0].comparisons[0];
  EXPECT_EQ(haHe.test.n1, 5u);
  EXPECT_EQ(haHe.test.n2, 5u);
  EXPECT_EQ(haHe.test.u, 0.0);
  EXPECT_NEAR(haHe.test.p, 1.0 / 126.0, kTight);
  EXPECT_EQ(haHe.test.probabilityOfSuperiority, 0.0);
  EXPECT_EQ(haHe.test.rankBiserial, -1.0);

  const PairwiseComparison& haHl = families[0].comparisons[1];
  EXPECT_EQ(haHl.test.n1, 5u);
  EXPECT_EQ(haHl.test.n2, 3u);
  EXPECT_EQ(haHl.test.u1, 3.0);
  EXPECT_EQ(haHl.test.u2, 12.0);
  EXPECT_EQ(haHl.test.u, 3.0);
  EXPECT_EQ(haHl.test.method, MannWhitneyMethod::Exact);
  EXPECT_NEAR(haHl.test.p, 0.25, kTight);
  EXPECT_NEAR(haHl.test.probabilityOfSuperiority, 0.2, kTight);
  EXPECT_NEAR(haHl.test.rankBiserial, -0.6, kTight);
  // Medians 3 and 11: the second is larger (though the first wins 3 pairs of 15).
  EXPECT_EQ(haHl.largerByMedian, LargerGroup::Second);

  const PairwiseComparison& heHl = families[0].comparisons[2];
  EXPECT_EQ(heHl.test.u1, 5.0);
  EXPECT_EQ(heHl.test.u, 5.0);
  EXPECT_NEAR(heHl.test.p, 4.0 / 7.0, kTight);
  EXPECT_NEAR(heHl.test.probabilityOfSuperiority, 1.0 / 3.0, kTight);
  EXPECT_NEAR(heHl.test.rankBiserial, -1.0 / 3.0, kTight);

  const PairwiseComparison& haTa = families[1].comparisons[0];
  EXPECT_EQ(haTa.test.u1, 15.0);
  EXPECT_EQ(haTa.test.u, 0.0);
  EXPECT_NEAR(haTa.test.p, 1.0 / 28.0, kTight);
  EXPECT_EQ(haTa.test.probabilityOfSuperiority, 1.0);
  EXPECT_EQ(haTa.test.rankBiserial, 1.0);
  EXPECT_EQ(haTa.largerByMedian, LargerGroup::First);
}

TEST(BatchComparisonsTest, HolmIsAppliedWithinEachFamily) {
  const std::vector<ComparisonFamily> families = compareExperiments(sixExperiments(), {});
  ASSERT_EQ(families.size(), 2u);
  ASSERT_EQ(families[0].comparisons.size(), 3u);
  EXPECT_NEAR(families[0].comparisons[0].pAdjusted, 1.0 / 42.0, kTight);
  EXPECT_NEAR(families[0].comparisons[1].pAdjusted, 0.5, kTight);
  EXPECT_NEAR(families[0].comparisons[2].pAdjusted, 4.0 / 7.0, kTight);
  // Not adjusted for the other family's comparisons.
  ASSERT_EQ(families[1].comparisons.size(), 1u);
  EXPECT_NEAR(families[1].comparisons[0].pAdjusted, 1.0 / 28.0, kTight);
  EXPECT_EQ(families[1].comparisons[0].pAdjusted, families[1].comparisons[0].test.p);
}

// Named pairs make a family of their own, last, Holm-adjusted among themselves; the automatic
// families are the same as without them. By hand:
//   TA-HE  3+5  U1 = 0            U = 0  p = 2/56 = 1/28   A = 0      r = -1
//   HL-HA  3+5  U1 = 12, U2 = 3   U = 3  p = 1/4           A = 12/15  r = +9/15
// Holm (m = 2): 1/28 x 2 = 1/14; max(1/14, 1/4 x 1) = 1/4.
TEST(BatchComparisonsTest, NamedPairsAreAFamilyOfTheirOwn) {
  const std::vector<ComparisonFamily> families =
      compareExperiments(sixExperiments(), {{"TA", "HE"}, {"HL", "HA"}});
  ASSERT_THAT(familyNames(families),
              ElementsAre("methods within HexaL3J", "robots within angles", "chosen pairs"));
  const ComparisonFamily& chosen = families[2];
  EXPECT_THAT(pairsOf(chosen), ElementsAre(Pair{"TA", "HE"}, Pair{"HL", "HA"}));
  const PairwiseComparison& taHe = chosen.comparisons[0];
  EXPECT_EQ(taHe.test.n1, 3u);
  EXPECT_EQ(taHe.test.n2, 5u);
  EXPECT_EQ(taHe.test.u1, 0.0);
  EXPECT_NEAR(taHe.test.p, 1.0 / 28.0, kTight);
  EXPECT_EQ(taHe.test.rankBiserial, -1.0);
  EXPECT_NEAR(taHe.pAdjusted, 1.0 / 14.0, kTight);
  const PairwiseComparison& hlHa = chosen.comparisons[1];
  EXPECT_EQ(hlHa.test.u1, 12.0);
  EXPECT_EQ(hlHa.test.u, 3.0);
  EXPECT_NEAR(hlHa.test.p, 0.25, kTight);
  EXPECT_NEAR(hlHa.test.probabilityOfSuperiority, 0.8, kTight);
  EXPECT_NEAR(hlHa.test.rankBiserial, 0.6, kTight);
  EXPECT_NEAR(hlHa.pAdjusted, 0.25, kTight);
  // The automatic families keep their own adjustment.
  EXPECT_NEAR(families[0].comparisons[0].pAdjusted, 1.0 / 42.0, kTight);
  EXPECT_NEAR(families[1].comparisons[0].pAdjusted, 1.0 / 28.0, kTight);
  // A pair named twice is compared twice (Holm counts it twice: 1/28 x 2 = 1/14 for both).
  const std::vector<ComparisonFamily> twice =
      compareExperiments(sixExperiments(), {{"TA", "HE"}, {"TA", "HE"}});
  ASSERT_EQ(twice.back().comparisons.size(), 2u);
  EXPECT_NEAR(twice.back().comparisons[0].pAdjusted, 1.0 / 14.0, kTight);
  EXPECT_NEAR(twice.back().comparisons[1].pAdjusted, 1.0 / 14.0, kTight);
}

TEST(BatchComparisonsTest, ANamedLabelMustBeAnExperimentWithTwoRuns) {
  const BatchReport report = sixExperiments();
  EXPECT_EQ(testing::inputErrorOf([&] {
              compareExperiments(report, {{"HA", "XX"}});
            }),
            "--compare HA:XX: XX is not an experiment of this batch with at least 2 finished runs");
  EXPECT_EQ(testing::inputErrorOf([&] {
              compareExperiments(report, {{"XX", "YY"}});
            }),
            "--compare XX:YY: XX is not an experiment of this batch with at least 2 finished runs");
  // TE has one run, TL none: both are left out, named or not.
  EXPECT_EQ(testing::inputErrorOf([&] {
              compareExperiments(report, {{"TE", "HA"}});
            }),
            "--compare TE:HA: TE is not an experiment of this batch with at least 2 finished runs");
  EXPECT_EQ(testing::inputErrorOf([&] {
              compareExperiments(report, {{"HA", "HE"}, {"HA", "TL"}});
            }),
            "--compare HA:TL: TL is not an experiment of this batch with at least 2 finished runs");
}

TEST(BatchComparisonsTest, NothingToCompare) {
  BatchReport report;
  EXPECT_THAT(compareExperiments(report, {}), IsEmpty());
  // One experiment per robot and method: no two share either.
  report.experiments = {experiment("a", "HexaL3J", "angles", {1, 2}),
                        experiment("b", "TetraL3J", "ellipse", {3, 4})};
  EXPECT_THAT(compareExperiments(report, {}), IsEmpty());
  // Two of one robot, but one of them with a single run.
  report.experiments = {experiment("a", "HexaL3J", "angles", {1, 2}),
                        experiment("b", "HexaL3J", "ellipse", {3})};
  EXPECT_THAT(compareExperiments(report, {}), IsEmpty());
}

// The comparisons as summary.md prints them: n as n1+n2, U, p with "(exact)", Holm's p, A, r
// with its sign and the label of the larger median; p below 0.0001 as "< 0.0001".
TEST(BatchComparisonsTest, TheMarkdownTablesPrintTheComparisons) {
  const BatchReport report = sixExperiments();
  const std::string md = summaryMarkdown(report, compareExperiments(report, {{"HL", "HA"}}));
  EXPECT_THAT(md, HasSubstr("# Batch batches/six\n"));
  EXPECT_THAT(md, HasSubstr("\n### methods within HexaL3J\n\n| first | second | n | U | p | p (Holm) | A | r "
                            "| larger median |\n"
                            "|---|---|---|---|---|---|---|---|---|\n"
                            "| HA | HE | 5+5 | 0 | 0.0079 (exact) | 0.0238 | 0.00 | -1.00 | HE |\n"
                            "| HA | HL | 5+3 | 3 | 0.2500 (exact) | 0.5000 | 0.20 | -0.60 | HL |\n"
                            "| HE | HL | 5+3 | 5 | 0.5714 (exact) | 0.5714 | 0.33 | -0.33 | HL |\n"));
  EXPECT_THAT(
      md,
      HasSubstr(
          "\n### robots within angles\n\n| first | second | n | U | p | p (Holm) | A | r | larger median |\n"
          "|---|---|---|---|---|---|---|---|---|\n"
          "| HA | TA | 5+3 | 0 | 0.0357 (exact) | 0.0357 | 1.00 | +1.00 | HA |\n"));
  EXPECT_THAT(
      md,
      HasSubstr("\n### chosen pairs\n\n| first | second | n | U | p | p (Holm) | A | r | larger median |\n"
                "|---|---|---|---|---|---|---|---|---|\n"
                "| HL | HA | 3+5 | 3 | 0.2500 (exact) | 0.2500 | 0.80 | +0.60 | HL |\n"));
  // Runs short of the plan are shown as "n of planned"; an experiment without runs has no figures.
  BatchReport partial = sixExperiments();
  partial.experiments[3].plannedRuns = 5;
  partial.experiments[5].plannedRuns = 5;
  const std::string short_ = summaryMarkdown(partial, {});
  EXPECT_THAT(short_, HasSubstr("| TA | TetraL3J | angles | trot | 3 of 5 | -2.000 ± 1.000 | 2.000 ± 1.000 | "
                                "1.000 ± 0.000 | 2.00 ± 0.00 |\n"));
  EXPECT_THAT(short_, HasSubstr("| TL | TetraL3J | locus | trot | 0 of 5 | – | – | – | – |\n"));
  // 10 + 10 completely separated: p = 2 / C(20, 10) = 2 / 184756, about 1.1e-5.
  BatchReport far;
  far.experiments = {experiment("lo", "R", "angles", {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}),
                     experiment("hi", "R", "ellipse", {11, 12, 13, 14, 15, 16, 17, 18, 19, 20})};
  const std::vector<ComparisonFamily> farFamilies = compareExperiments(far, {});
  EXPECT_NEAR(farFamilies[0].comparisons[0].test.p, 2.0 / 184756.0, kTight);
  EXPECT_THAT(summaryMarkdown(far, farFamilies),
              HasSubstr("| lo | hi | 10+10 | 0 | < 0.0001 (exact) | < 0.0001 | 0.00 | -1.00 | hi |\n"));
}

// The front hypervolumes of the chosen pairs, compared as F is: 3 + 3 separated runs give U = 0
// and the exact two-sided p = 2 / C(6, 3) = 0.1; a run without a walk log is left out.
TEST(BatchComparisonsTest, FrontHypervolumesOfTheChosenPairs) {
  BatchReport report;
  report.experiments = {experiment("ga", "R", "angles", {1, 1, 1, 1}),
                        experiment("mo", "R", "angles", {1, 1, 1})};
  const double volumes[2][4] = {{1.0, 2.0, 3.0, 99.0}, {4.0, 5.0, 6.0, 0.0}};
  for (int e = 0; e < 2; ++e)
    for (std::size_t i = 0; i < report.experiments[e].runs.size(); ++i) {
      RunRecord& r = report.experiments[e].runs[i];
      r.hasFront = i < 3;  // ga's fourth run is published: no walk log
      r.frontHypervolume = volumes[e][i];
      r.frontSize = 2.0;
    }
  EXPECT_TRUE(compareFrontHypervolumes(report, {}).empty());
  const std::vector<ComparisonFamily> families = compareFrontHypervolumes(report, {{"ga", "mo"}});
  ASSERT_EQ(families.size(), 1u);
  EXPECT_EQ(families[0].name, "front hypervolume");
  const PairwiseComparison& c = families[0].comparisons.at(0);
  EXPECT_EQ(c.test.n1, 3u);
  EXPECT_EQ(c.test.u, 0.0);
  EXPECT_NEAR(c.test.p, 0.1, kTight);
  const std::string md = summaryMarkdown(report, {}, families);
  EXPECT_THAT(md, HasSubstr("| ga | 3 | 2.0 ± 0.0 | 2.000 ± 1.000 | 2.000 |\n"));
  EXPECT_THAT(md, HasSubstr("| mo | 3 | 2.0 ± 0.0 | 5.000 ± 1.000 | 5.000 |\n"));
  EXPECT_THAT(md, HasSubstr("| ga | mo | 3+3 | 0 | 0.1000 (exact) | 0.1000 | 0.00 | -1.00 | mo |\n"));
  EXPECT_THAT(testing::inputErrorOf([&] {
                compareFrontHypervolumes(report, {{"ga", "nope"}});
              }),
              HasSubstr("--compare ga:nope: nope is not an experiment"));
}

}  // namespace
}  // namespace leggen
