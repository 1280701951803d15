#include "leggen/stats/mann_whitney.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "leggen/common/assert.h"
#include "leggen/stats/ranks.h"

namespace leggen {
namespace {

// The pooled sample, sample 1 first.
std::vector<double> pool(std::span<const double> sample1, std::span<const double> sample2) {
  std::vector<double> pooled(sample1.begin(), sample1.end());
  pooled.insert(pooled.end(), sample2.begin(), sample2.end());
  return pooled;
}

// z of the normal approximation (formulas at the top of the header), or 0 if sigma is 0.
double normalZ(double u1, double n1, double n2, double tieSum, bool continuityCorrection) {
  const double n = n1 + n2;
  const double variance = n1 * n2 / 12.0 * ((n + 1.0) - tieSum / (n * (n - 1.0)));
  if (!(variance > 0.0)) return 0.0;  // every value tied: no evidence either way
  const double deviation = u1 - n1 * n2 / 2.0;
  const double correction = continuityCorrection ? 0.5 : 0.0;
  const double magnitude = std::max(std::abs(deviation) - correction, 0.0);
  return std::copysign(magnitude, deviation) / std::sqrt(variance);
}

// Two-sided p of a standard normal z: 2 (1 - Phi(|z|)), via erfc to keep far tails accurate.
double twoSidedNormalP(double z) { return std::erfc(std::abs(z) / std::sqrt(2.0)); }

bool useExact(MannWhitneyMethod method, bool hasTies, std::size_t n1, std::size_t n2) {
  if (method == MannWhitneyMethod::Exact) return true;
  if (method == MannWhitneyMethod::Normal) return false;
  return !hasTies && n1 <= kExactMaxSampleSize && n2 <= kExactMaxSampleSize;
}

}  // namespace

std::vector<double> mannWhitneyNullCounts(std::size_t n1, std::size_t n2) {
  LEG_DEMAND(n1 >= 1 && n2 >= 1, "the null distribution of U needs two non-empty samples");
  // c(u; m, n) = c(u; n, m): recur over the smaller size to save memory.
  const std::size_t m = std::min(n1, n2);
  const std::size_t n = std::max(n1, n2);

  // counts[i][u] = c(u; i, j) for the current j, starting at j = 0 (U is 0 whatever i is).
  std::vector<std::vector<double>> counts(m + 1, std::vector<double>(m * n + 1, 0.0));
  for (auto& row : counts) row[0] = 1.0;

  // Raise j one at a time. Rows go up in i, so counts[i - 1] already holds j while counts[i]
  // still holds j - 1: c(u; i, j) = c(u - j; i - 1, j) + c(u; i, j - 1), u up to i j.
  for (std::size_t j = 1; j <= n; ++j) {
    for (std::size_t i = 1; i <= m; ++i) {
      for (std::size_t u = j; u <= i * j; ++u) counts[i][u] += counts[i - 1][u - j];
    }
  }
  return counts[m];
}

double mannWhitneyExactPValue(double u, std::size_t n1, std::size_t n2) {
  const double pairs = static_cast<double>(n1) * static_cast<double>(n2);
  LEG_DEMAND(u >= 0.0 && u <= pairs && u == std::floor(u), "an exact U is an integer in [0, n1 n2]");
  const std::vector<double> counts = mannWhitneyNullCounts(n1, n2);

  // Smaller tail P(U <= min(u, n1 n2 - u)), doubled (the distribution is symmetric).
  const auto tailEnd = static_cast<std::size_t>(std::min(u, pairs - u));
  const double tail = std::accumulate(counts.begin(), counts.begin() + tailEnd + 1, 0.0);
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  return std::min(1.0, 2.0 * tail / total);
}

MannWhitneyResult mannWhitneyTest(std::span<const double> sample1, std::span<const double> sample2,
                                  const MannWhitneyOptions& options) {
  LEG_DEMAND(!sample1.empty() && !sample2.empty(), "the U test needs two non-empty samples");
  MannWhitneyResult r;
  r.n1 = sample1.size();
  r.n2 = sample2.size();
  const auto n1 = static_cast<double>(r.n1);
  const auto n2 = static_cast<double>(r.n2);

  // U1 and U2 from the rank sum of sample 1 in the pooled ranking.
  const Ranking ranking = rankWithTies(pool(sample1, sample2));
  r.rankSum1 = std::accumulate(ranking.ranks.begin(), ranking.ranks.begin() + sample1.size(), 0.0);
  r.u1 = r.rankSum1 - n1 * (n1 + 1.0) / 2.0;
  r.u2 = n1 * n2 - r.u1;
  r.u = std::min(r.u1, r.u2);
  r.hasTies = ranking.hasTies();

  // Effect sizes.
  r.probabilityOfSuperiority = r.u1 / (n1 * n2);
  r.rankBiserial = (r.u1 - r.u2) / (n1 * n2);

  // p-value: exact when allowed, otherwise the normal approximation.
  r.z = normalZ(r.u1, n1, n2, ranking.tieSum, options.continuityCorrection);
  if (useExact(options.method, r.hasTies, r.n1, r.n2)) {
    LEG_DEMAND(!r.hasTies, "the exact U test has no ties (use Auto or Normal)");
    r.method = MannWhitneyMethod::Exact;
    r.p = mannWhitneyExactPValue(r.u, r.n1, r.n2);
  } else {
    r.method = MannWhitneyMethod::Normal;
    r.p = twoSidedNormalP(r.z);
  }
  return r;
}

}  // namespace leggen
