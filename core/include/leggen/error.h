// Errors raised by the engine.
//
// Three kinds of failure get three treatments (core/DESIGN.md):
//  - programmer errors: LEG_DEMAND / LEG_ASSERT (leggen/assert.h);
//  - bad user input (robot, parameter, genome files, command-line values): InputError, thrown
//    before any state changes, with a message that names the file, the field and the problem;
//  - expected outcomes of a walk (fell, blew up): values of WalkOutcome, never exceptions.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace leggen {

/// Bad user input. what() holds every problem found, one per line, each of the form
/// "robots/x.json: legs.thigh.size[1]: must be > 0 m, got -0.12".
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> problems);
  explicit InputError(const std::string& problem) : InputError(std::vector<std::string>{problem}) {}

  /// The problems, one message each, in the order they were found.
  const std::vector<std::string>& problems() const { return m_problems; }

 private:
  std::vector<std::string> m_problems;
};

}  // namespace leggen
