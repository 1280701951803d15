// The genetic operators of the simple GA, as free functions (pagmo `genetic_operators` style), so
// each can be tested alone. They reproduce GAlib 2.4's defaults for a real genome with bounded
// alleles (GARealGenome): linear fitness scaling (GALinearScaling), roulette-wheel selection
// (GARouletteWheelSelector), uniform crossover (GA1DArrayGenome::UniformCrossover) and the
// Gaussian mutator (GARealGaussianMutator).
//
// Randomness comes only from the Rng passed in, consumed in the order documented per function.
// GAlib works in float; these work in double (the random streams differ from GAlib's anyway).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "leggen/common/rng.h"
#include "leggen/ga/genome.h"

namespace leggen {

// ---------------------------------------------------------------------------------------------
// Linear fitness scaling (Goldberg 1989, pp. 76-79; GAlib GALinearScaling)
// ---------------------------------------------------------------------------------------------

/// GAlib's default multiplier C for linear scaling (gaDefLinearScalingMultiplier): the best
/// individual gets C times the average scaled fitness.
inline constexpr double kLinearScalingMultiplier = 1.2;

/// How raw scores that may be negative are fed to the linear scaling.
enum class ScalingMode {
  /// Exactly GAlib: if any raw score is < 0, GALinearScaling reports an error and sets every
  /// scaled fitness to 0, so roulette selection becomes uniform (random) for that generation.
  Faithful,
  /// The remedy (default): if the lowest raw score m of the population is < 0, every score s is
  /// replaced by s - m (the worst becomes exactly 0) before GAlib's linear scaling is applied.
  /// When no raw score is negative this is identical to Faithful.
  Shift,
};

/// "faithful" or "shift": the name a run records.
std::string_view scalingModeName(ScalingMode mode);
/// Inverse of scalingModeName; nullopt for an unknown name.
std::optional<ScalingMode> parseScalingMode(std::string_view name);

/// Coefficients of the scaled fitness f' = a * f + b.
struct LinearScaling {
  double a = 1.0;
  double b = 0.0;
};

/// GALinearScaling's coefficients from the population's raw min, max and mean (multiplier c > 1):
///  - all scores equal (max == mean, or max == min): a = 1, b = 0 (no scaling);
///  - if min > (c * mean - max) / (c - 1) (Goldberg's "prescale" test: the scaled minimum stays
///    >= 0): delta = max - mean, a = (c - 1) * mean / delta, b = mean * (max - c * mean) / delta,
///    which keeps the mean and maps max to c * mean;
///  - otherwise stretch so that min maps to 0: delta = mean - min, a = mean / delta,
///    b = -min * mean / delta (keeps the mean).
/// Precondition: min <= mean <= max, c > 1.
LinearScaling linearScalingCoefficients(double min, double max, double mean,
                                        double multiplier = kLinearScalingMultiplier);

/// Scaled fitness of every raw score, as GAlib's GALinearScaling::evaluate computes it (with the
/// negative-score treatment chosen by `mode`): the coefficients above from the (possibly shifted)
/// scores, then f' = a * f + b, truncated at 0 (round-off). Result has raw.size() values >= 0.
/// Precondition: raw is non-empty and finite.
std::vector<double> scaleFitness(std::span<const double> raw, ScalingMode mode,
                                 double multiplier = kLinearScalingMultiplier);

// ---------------------------------------------------------------------------------------------
// Roulette-wheel selection (GARouletteWheelSelector on scaled fitness)
// ---------------------------------------------------------------------------------------------

/// Fitness-proportional selection: index i is drawn with probability w_i / sum(w). If all weights
/// are equal (including all zero), every index is equally likely, as in GAlib.
class RouletteWheel {
 public:
  /// Precondition: weights non-empty, finite and >= 0.
  explicit RouletteWheel(std::span<const double> weights);

  /// Draws one index with one rng.uniform(): the first i whose normalised partial sum exceeds it.
  /// An index with weight 0 is never drawn (unless all weights are 0).
  std::size_t spin(Rng& rng) const;

  std::size_t size() const { return m_cumulative.size(); }
  /// Probability that spin() returns i.
  double probability(std::size_t i) const;

 private:
  std::vector<double> m_cumulative;  // normalised partial sums, last one is 1
};

// ---------------------------------------------------------------------------------------------
// Uniform crossover (GA1DArrayGenome::UniformCrossover)
// ---------------------------------------------------------------------------------------------

/// Two children from two parents: for each gene i (in index order) one rng.bernoulli(0.5) decides
/// whether sister gets mom[i] and brother dad[i], or the other way round (complementary children).
/// Precondition: mom.size() == dad.size(). sister and brother are resized.
void uniformCrossover(const Genes& mom, const Genes& dad, Genes& sister, Genes& brother, Rng& rng);

/// One child (GAlib's crossover with a single child, used for the last member of an odd-sized
/// population): gene i comes from mom or dad with one rng.bernoulli(0.5) each, in index order.
Genes uniformCrossover(const Genes& mom, const Genes& dad, Rng& rng);

// ---------------------------------------------------------------------------------------------
// Gaussian mutation for bounded reals (GARealGaussianMutator)
// ---------------------------------------------------------------------------------------------

/// How GARealGaussianMutator spends a mutation probability p on a genome of `length` genes.
/// GAlib computes nMut = p * length in float; so does this.
struct MutationPlan {
  /// true when p * length < 1: one coin flip with probability p per gene.
  bool perGeneCoin = true;
  /// Otherwise: the number of steps, ceil(p * length), each on a gene picked uniformly at
  /// random with replacement (so at length 26 and p 0.05 every child gets exactly two steps).
  int steps = 0;
};

/// The plan for probability p and a genome length. p <= 0 gives {true, 0} and no draws at all.
MutationPlan mutationPlan(double p, std::size_t length);

/// Mutates `genes` in place: each mutated gene gets a unit-variance Gaussian step (rng.gaussian(),
/// whatever the gene's range, as GAlib does) and is then clamped to its bounds.
/// Draw order: coin regime, for each gene in index order one rng.bernoulli(p), and if it comes up
/// one rng.gaussian(); counted regime, per step one rng.below(length) then one rng.gaussian().
/// Returns the number of steps taken (a clamped step that leaves a gene unchanged still counts).
/// Precondition: genes.size() == bounds.size(), genes within bounds, 0 <= p <= 1.
int gaussianMutate(Genes& genes, std::span<const GeneBounds> bounds, double p, Rng& rng);

}  // namespace leggen
