#include "leggen/common/error.h"

namespace leggen {
namespace {

std::string joinLines(const std::vector<InputProblem>& problems) {
  std::string text;
  for (const InputProblem& p : problems) {
    if (!text.empty()) text += '\n';
    text += p.text();
  }
  return text;
}

std::vector<InputProblem> asSentences(const std::vector<std::string>& lines) {
  std::vector<InputProblem> out;
  for (const std::string& line : lines) out.push_back({"", "", line});
  return out;
}

}  // namespace

std::string InputProblem::text() const {
  std::string out;
  for (const std::string* part : {&file, &field, &message}) {
    if (part->empty()) continue;
    if (!out.empty()) out += ": ";
    out += *part;
  }
  return out;
}

InputError::InputError(std::vector<InputProblem> problems)
    : std::runtime_error(joinLines(problems)), m_problems(std::move(problems)) {}

InputError::InputError(const std::vector<std::string>& problems) : InputError(asSentences(problems)) {}

std::vector<std::string> InputError::problems() const {
  std::vector<std::string> out;
  for (const InputProblem& p : m_problems) out.push_back(p.text());
  return out;
}

}  // namespace leggen
