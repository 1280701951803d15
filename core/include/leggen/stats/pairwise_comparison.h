// One pairwise comparison of two groups, as the batch report prints it: sizes, medians, the
// Mann-Whitney U test, its effect sizes and the Holm-adjusted p-value within its family.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "leggen/stats/mann_whitney.h"

namespace leggen {

/// Which group has the larger median.
enum class LargerGroup { First, Second, Neither };

/// The result of comparing group 1 with group 2 (a plain copyable value).
struct PairwiseComparison {
  std::string name1;     // label of group 1 (e.g. an experiment's label)
  std::string name2;     // label of group 2
  double median1 = 0.0;  // type 7 median of group 1 (leggen/stats/descriptive.h)
  double median2 = 0.0;  // type 7 median of group 2
  LargerGroup largerByMedian = LargerGroup::Neither;
  /// n1, n2, U1, U2, U, p, z and the effect sizes, of group 1 against group 2.
  MannWhitneyResult test;
  /// test.p adjusted by Holm within the family of comparisons it was reported with
  /// (adjustHolm); equal to test.p for a family of one, which is what compareGroups sets.
  double pAdjusted = 1.0;
};

/// Compares two groups with the two-sided Mann-Whitney U test (options as mannWhitneyTest).
/// Preconditions: both samples non-empty and finite (as mannWhitneyTest).
PairwiseComparison compareGroups(std::string name1, std::span<const double> sample1, std::string name2,
                                 std::span<const double> sample2, const MannWhitneyOptions& options = {});

/// Sets pAdjusted of every comparison of the family to the Holm adjustment (holmAdjust) of their
/// test.p values. An empty family is left alone.
void adjustHolm(std::span<PairwiseComparison> family);

/// Name of the group with the larger median, or "" when the medians are equal. The view points
/// into `comparison` and lives as long as it.
std::string_view largerGroupName(const PairwiseComparison& comparison);

}  // namespace leggen
