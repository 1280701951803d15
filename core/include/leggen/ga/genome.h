// Genomes handed out by the optimizers: bounded real genes, with the score an evaluator gave them.
//
// The optimizers know nothing of robots: a gene is a real number in its own units (whatever the
// gait method decides: a joint angle in rad, a phase fraction, a velocity factor k...), bounded by
// the allele range of the parameter it encodes.
#pragma once

#include <cstddef>
#include <vector>

namespace leggen {

/// The allele range of one gene: every genome an optimizer hands out has lo <= gene <= hi.
/// Units are those of the gene. lo == hi is allowed (the gene is then fixed at lo).
struct GeneBounds {
  double lo = 0.0;
  double hi = 1.0;

  friend bool operator==(const GeneBounds&, const GeneBounds&) = default;
};

/// The genes of one genome, one value per GeneBounds, in the same order.
using Genes = std::vector<double>;

/// One member of a population. `fitness`, `objectives` and `violation` are meaningful only when
/// `evaluated` is true; `fitness` is the raw score the evaluator reported (higher is better), not
/// a scaled value. A multi-objective optimizer (Nsga2) selects on `objectives` (each MINIMISED) and
/// `violation` (how far a constraint is broken: 0 feasible, larger worse) alone; `fitness` still
/// drives the best-so-far, the statistics and the champion. Single-objective runs leave
/// `objectives` empty and `violation` 0.
struct Individual {
  Genes genes;
  double fitness = 0.0;
  bool evaluated = false;
  // Both with a default initializer, so the brace-initialised {genes, fitness, evaluated} of the
  // single-objective code stays clean under -Wmissing-field-initializers.
  std::vector<double> objectives{};
  double violation = 0.0;

  friend bool operator==(const Individual&, const Individual&) = default;
};

/// Checks that there is at least one gene and that every range is finite with lo <= hi.
/// @throws InputError listing every bad range, e.g. "bounds[3]: lo must be <= hi, got [2, 1]".
void validateBounds(const std::vector<GeneBounds>& bounds);

/// Index of the individual with the highest fitness; ties go to the lowest index.
/// Precondition: `population` is non-empty and every member is evaluated.
std::size_t indexOfBest(const std::vector<Individual>& population);

/// Index of the individual with the lowest fitness; ties go to the highest index (the last one,
/// as GAlib's population sort puts the worst at the end).
/// Precondition: `population` is non-empty and every member is evaluated.
std::size_t indexOfWorst(const std::vector<Individual>& population);

}  // namespace leggen
