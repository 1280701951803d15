// Errors raised by the engine.
//
// Three kinds of failure get three treatments (core/DESIGN.md):
//  - programmer errors: LEG_DEMAND / LEG_ASSERT (leggen/common/assert.h);
//  - bad user input (robot, parameter, genome files, command-line values): InputError, thrown
//    before any state changes, with a message that names the file, the field and the problem;
//  - expected outcomes of a walk (fell, blew up): values of WalkOutcome, never exceptions.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace leggen {

/// One thing wrong with the input, located by its file and field path.
struct InputProblem {
  std::string file;     ///< the file, or the source ("--set walk.time=x"); may be empty
  std::string field;    ///< the field path ("legs.thigh.size[1]"); empty if it names no field
  std::string message;  ///< what is wrong ("must be > 0 m, got -0.12")

  /// "file: field: message", leaving out the parts that are empty.
  std::string text() const;
  bool operator==(const InputProblem&) const = default;
};

/// Bad user input. what() holds every problem found, one per line, each of the form
/// "robots/x.json: legs.thigh.size[1]: must be > 0 m, got -0.12".
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<InputProblem> problems);
  /// Problems known only as whole sentences (no file or field of their own).
  explicit InputError(const std::vector<std::string>& problems);
  explicit InputError(const std::string& problem) : InputError(std::vector<std::string>{problem}) {}

  /// The problems, in the order they were found.
  const std::vector<InputProblem>& details() const { return m_problems; }
  /// The same as lines of text, each InputProblem::text().
  std::vector<std::string> problems() const;

 private:
  std::vector<InputProblem> m_problems;
};

}  // namespace leggen
