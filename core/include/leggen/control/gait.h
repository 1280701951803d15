// Gait methods, patterns, genome layouts and the controller interface (docs/method.md).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "leggen/robot/params.h"
#include "leggen/robot/robot_model.h"

namespace leggen {

enum class GaitMethod { Angles, Locus, Ellipse };
enum class GaitPattern { Trot, Walk };

std::string toString(GaitMethod method);
std::string toString(GaitPattern pattern);
/// Parses "angles", "locus", "ellipse" (and "trot", "walk"). @throws InputError naming `what`.
GaitMethod parseGaitMethod(const std::string& text, const std::string& what = "method");
GaitPattern parseGaitPattern(const std::string& text, const std::string& what = "pattern");

/// One gene of a genome: its name (used in genome files), bounds and meaning.
struct GeneInfo {
  std::string name;     ///< e.g. "s0.FL.hip"
  double lo;            ///< lower bound, in the gene's unit
  double hi;            ///< upper bound
  std::string unit;     ///< "rad", "m", "s", "1/s" or "" (a fraction)
  std::string meaning;  ///< one line for `leggen-cli genome`
};

using GenomeLayout = std::vector<GeneInfo>;

/// Drives the hip and knee of every leg. Called every control period; never allocates.
class GaitController {
 public:
  virtual ~GaitController() = default;
  /// `t`: s since the walk started. `angles`: the driven joints' encoder readings (rad), leg-major
  /// (leg 0 hip, leg 0 knee, leg 1 hip, ...). Writes the joint velocity commands (rad/s) into
  /// `velocities` (same layout); the walk limits them to the motors' maximum speed.
  virtual void control(double t, std::span<const double> angles, std::span<double> velocities) = 0;
};

/// Whether `method` can be combined with `pattern`; if not, `why` says why.
bool gaitCombinationAllowed(GaitMethod method, GaitPattern pattern, std::string* why = nullptr);

/// The genome layout of `method` for `model` under `params`.
/// @throws InputError if the method is not available or does not combine with the pattern.
GenomeLayout genomeLayout(GaitMethod method, GaitPattern pattern, const RobotModel& model,
                          const Params& params);

/// A controller for `genome` (laid out as genomeLayout() says; checked: size and bounds).
/// The controller keeps references to nothing but its own copies.
/// @throws InputError on a genome of the wrong size or out of bounds.
std::unique_ptr<GaitController> makeGaitController(GaitMethod method, GaitPattern pattern,
                                                   const RobotModel& model, const Params& params,
                                                   std::span<const double> genome);

}  // namespace leggen
