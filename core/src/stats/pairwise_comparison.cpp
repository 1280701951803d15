#include "leggen/stats/pairwise_comparison.h"

#include <utility>
#include <vector>

#include "leggen/stats/descriptive.h"
#include "leggen/stats/holm.h"

namespace leggen {

PairwiseComparison compareGroups(std::string name1, std::span<const double> sample1, std::string name2,
                                 std::span<const double> sample2, const MannWhitneyOptions& options) {
  PairwiseComparison c;
  c.test = mannWhitneyTest(sample1, sample2, options);  // checks the preconditions first
  c.name1 = std::move(name1);
  c.name2 = std::move(name2);
  c.median1 = median(sample1);
  c.median2 = median(sample2);
  if (c.median1 > c.median2) c.largerByMedian = LargerGroup::First;
  if (c.median2 > c.median1) c.largerByMedian = LargerGroup::Second;
  c.pAdjusted = c.test.p;
  return c;
}

void adjustHolm(std::span<PairwiseComparison> family) {
  std::vector<double> raw;
  raw.reserve(family.size());
  for (const PairwiseComparison& c : family) raw.push_back(c.test.p);
  const std::vector<double> adjusted = holmAdjust(raw);
  for (std::size_t i = 0; i < family.size(); ++i) family[i].pAdjusted = adjusted[i];
}

std::string_view largerGroupName(const PairwiseComparison& comparison) {
  switch (comparison.largerByMedian) {
    case LargerGroup::First: return comparison.name1;
    case LargerGroup::Second: return comparison.name2;
    case LargerGroup::Neither: break;
  }
  return {};
}

}  // namespace leggen
