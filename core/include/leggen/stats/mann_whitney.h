// The two-sided Mann-Whitney U test (Wilcoxon rank-sum test) for two independent samples, with
// its effect sizes. Pure functions: no I/O, no state, safe to call from any thread.
//
// Statistic. Pool the n1 + n2 = N values and rank them 1..N, ties getting mid-ranks. With R1 the
// rank sum of sample 1,
//   U1 = R1 - n1 (n1 + 1) / 2 = #{(i, j): x_i > y_j} + 1/2 #{(i, j): x_i = y_j},
//   U2 = n1 n2 - U1.
// U1 is the number of (sample 1, sample 2) pairs that sample 1 wins, a tie counting one half
// (R's wilcox.test prints it as W). The reported U is min(U1, U2), the statistic the published
// tables list; both U1 and U2 are kept.
//
// Two-sided p-value, for H0 "both samples come from one continuous distribution":
//  - Exact, used by MannWhitneyMethod::Auto when the pooled sample has no ties and n1, n2 <= 50
//    (kExactMaxSampleSize): p = min(1, 2 P(U <= min(U1, U2))), with the null distribution of U
//    enumerated by Mann & Whitney's (1947) recurrence (see mannWhitneyNullCounts). The null
//    distribution is symmetric about n1 n2 / 2, so this doubles the smaller tail.
//  - Normal approximation otherwise (any tie, or a sample larger than 50):
//      mu = n1 n2 / 2,
//      sigma^2 = n1 n2 / 12 [ (N + 1) - sum(t^3 - t) / (N (N - 1)) ]   (t = size of a tie group),
//      z = sign(U1 - mu) max(|U1 - mu| - 1/2, 0) / sigma,   p = 2 (1 - Phi(|z|)).
//    The 1/2 is the continuity correction (optional). Clamping at 0 keeps the correction from
//    overshooting the centre, so |U1 - mu| <= 1/2 gives p = 1; R's wilcox.test does not clamp,
//    which only matters in that corner (where both p are close to 1). If every value is tied,
//    sigma = 0 and p = 1.
//
// Effect sizes (sample 1 against sample 2):
//  - common-language effect size / probability of superiority (McGraw & Wong 1992; Vargha &
//    Delaney's A, 2000): A = U1 / (n1 n2) = P(X > Y) + 1/2 P(X = Y), in [0, 1], 1/2 for no effect;
//  - rank-biserial correlation (Glass 1965; Kerby 2014's simple difference formula):
//    r = (U1 - U2) / (n1 n2) = 2 A - 1 = 1 - 2 U2 / (n1 n2), in [-1, 1].
//    Sign convention: r > 0 when sample 1 tends to be larger, r = 1 when every value of sample 1
//    exceeds every value of sample 2. The textbook form 1 - 2 U / (n1 n2) with U = min(U1, U2) is
//    |r|.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace leggen {

/// Largest sample size for which MannWhitneyMethod::Auto computes the exact p-value.
inline constexpr std::size_t kExactMaxSampleSize = 50;

/// How the p-value is computed.
enum class MannWhitneyMethod {
  /// Exact when there are no ties and n1, n2 <= kExactMaxSampleSize, Normal otherwise.
  Auto,
  /// The exact null distribution, whatever the sizes. Precondition: no ties in the pooled
  /// sample. Cost O(m^2 n^2) time and O(m^2 n) memory with m = min(n1, n2), n = max(n1, n2)
  /// (about 3 ms and 1 MB at 50 and 50, so forcing it on large samples is the caller's choice).
  Exact,
  /// The normal approximation with the tie correction (and the continuity correction if asked).
  Normal,
};

struct MannWhitneyOptions {
  MannWhitneyMethod method = MannWhitneyMethod::Auto;
  /// Subtract 1/2 from |U1 - mu| in the normal approximation (ignored by the exact method).
  bool continuityCorrection = true;
};

/// Everything the test found; see the top of this file for the formulas.
struct MannWhitneyResult {
  std::size_t n1 = 0;     // size of sample 1
  std::size_t n2 = 0;     // size of sample 2
  double rankSum1 = 0.0;  // R1, sum of the pooled mid-ranks of sample 1
  double u1 = 0.0;        // pairs won by sample 1 (ties count 1/2)
  double u2 = 0.0;        // pairs won by sample 2, n1 n2 - u1
  double u = 0.0;         // the reported statistic, min(u1, u2)
  bool hasTies = false;   // some value occurs twice in the pooled sample
  /// The method used: Exact or Normal (never Auto).
  MannWhitneyMethod method = MannWhitneyMethod::Exact;
  /// Two-sided p-value, in (0, 1].
  double p = 1.0;
  /// z of the normal approximation (tie-corrected, continuity-corrected if asked), positive when
  /// sample 1 tends to be larger. Filled for both methods; p comes from it only for Normal.
  double z = 0.0;
  double probabilityOfSuperiority = 0.5;  // A = u1 / (n1 n2)
  double rankBiserial = 0.0;              // r = (u1 - u2) / (n1 n2)
};

/// Two-sided Mann-Whitney U test of sample1 against sample2.
/// Preconditions: both samples non-empty, all values finite; with MannWhitneyMethod::Exact, no
/// ties. Swapping the samples swaps u1/u2, negates z and r, maps A to 1 - A and keeps p.
MannWhitneyResult mannWhitneyTest(std::span<const double> sample1, std::span<const double> sample2,
                                  const MannWhitneyOptions& options = {});

/// The exact null distribution of U for sizes n1 and n2 without ties: element u (0..n1 n2) is
/// the number of the C(N, n1) equally likely arrangements of the two samples in which sample 1
/// wins exactly u pairs. Computed with the recurrence of Mann & Whitney (1947), read off the
/// largest pooled value (from sample 1 it wins all n2 pairs, from sample 2 none):
///   c(u; i, j) = c(u - j; i - 1, j) + c(u; i, j - 1),   c(0; i, 0) = c(0; 0, j) = 1.
/// Counts are doubles: exact up to 2^53, and within a few ulps beyond (C(100, 50) ~ 1e29).
/// Precondition: n1 >= 1, n2 >= 1. Cost as MannWhitneyMethod::Exact.
std::vector<double> mannWhitneyNullCounts(std::size_t n1, std::size_t n2);

/// Exact two-sided p-value min(1, 2 P(U <= min(u, n1 n2 - u))) under H0 without ties.
/// Preconditions: n1 >= 1, n2 >= 1, u an integer in [0, n1 n2].
double mannWhitneyExactPValue(double u, std::size_t n1, std::size_t n2);

}  // namespace leggen
