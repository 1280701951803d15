#include "cli/args.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>

#include "leggen/common/error.h"

namespace leggen::cli {

std::string ParsedArgs::value(const std::string& name, const std::string& fallback) const {
  const auto it = m_values.find(name);
  return it == m_values.end() || it->second.empty() ? fallback : it->second.back();
}

std::vector<std::string> ParsedArgs::all(const std::string& name) const {
  const auto it = m_values.find(name);
  return it == m_values.end() ? std::vector<std::string>{} : it->second;
}

double ParsedArgs::number(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  const std::string text = value(name);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError("--" + name + ": must be a number, got '" + text + "'");
  return v;
}

long ParsedArgs::integer(const std::string& name, long fallback, long lo, long hi) const {
  if (!has(name)) return fallback;
  const std::string text = value(name);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0')
    throw InputError("--" + name + ": must be a whole number, got '" + text + "'");
  if (errno == ERANGE || v < lo || v > hi)
    throw InputError("--" + name + ": must be a whole number within [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "], got " + text);
  return v;
}

ArgParser::ArgParser(std::string command, std::string usage, std::string about)
    : m_command(std::move(command)), m_usage(std::move(usage)), m_about(std::move(about)) {}

void ArgParser::option(const std::string& name, const std::string& valueName, const std::string& help,
                       bool repeatable) {
  m_specs.push_back({name, valueName, help, true, repeatable});
}

void ArgParser::flag(const std::string& name, const std::string& help) {
  m_specs.push_back({name, "", help, false, false});
}

void ArgParser::positional(const std::string& name, const std::string& help) {
  m_positionals.emplace_back(name, help);
}

const ArgParser::Spec* ArgParser::find(const std::string& name) const {
  for (const Spec& s : m_specs)
    if (s.name == name) return &s;
  return nullptr;
}

bool ArgParser::wantsHelp(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") return true;
  return false;
}

ParsedArgs ArgParser::parse(const std::vector<std::string>& args) const {
  const std::string where = "leggen-cli " + m_command + ": ";
  ParsedArgs parsed;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      if (parsed.m_positional.size() >= m_positionals.size())
        throw InputError(where + "unexpected argument '" + arg + "' (see --help)");
      parsed.m_positional.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2), value;
    const auto eq = name.find('=');
    const bool inlineValue = eq != std::string::npos;
    if (inlineValue) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const Spec* spec = find(name);
    if (!spec) throw InputError(where + "unknown option --" + name + " (see --help)");
    if (!spec->takesValue) {
      if (inlineValue) throw InputError(where + "--" + name + " takes no value");
      parsed.m_values[name].push_back("");
      continue;
    }
    if (!inlineValue) {
      if (i + 1 >= args.size())
        throw InputError(where + "--" + name + " needs a value (" + spec->valueName + ")");
      value = args[++i];
    }
    if (!spec->repeatable && parsed.has(name))
      throw InputError(where + "--" + name + " given more than once");
    parsed.m_values[name].push_back(value);
  }
  if (parsed.m_positional.size() < m_positionals.size())
    throw InputError(where + "missing " + m_positionals[parsed.m_positional.size()].first + " (see --help)");
  return parsed;
}

std::string ArgParser::help() const {
  std::string text = "Usage: leggen-cli " + m_command + " " + m_usage + "\n\n" + m_about + "\n";
  if (!m_positionals.empty()) {
    text += "\nArguments:\n";
    for (const auto& [name, help] : m_positionals) text += "  " + name + "\n      " + help + "\n";
  }
  text += "\nOptions:\n";
  for (const Spec& s : m_specs) {
    text += "  --" + s.name + (s.takesValue ? " " + s.valueName : "") + "\n      " + s.help +
            (s.repeatable ? " (repeatable)" : "") + "\n";
  }
  text += "  --help\n      Show this help.\n";
  return text;
}

}  // namespace leggen::cli
