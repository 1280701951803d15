// A small command-line parser for leggen-cli's commands: --name VALUE options, --flag switches,
// repeatable options, and a generated --help text. Bad flags throw InputError (exit status 2).
#pragma once

#include <climits>
#include <map>
#include <string>
#include <vector>

namespace leggen::cli {

class ParsedArgs {
 public:
  bool has(const std::string& name) const { return m_values.count(name) > 0; }
  /// The value of an option given once (the last one if repeated); `fallback` if absent.
  std::string value(const std::string& name, const std::string& fallback = "") const;
  std::vector<std::string> all(const std::string& name) const;
  /// The value as a number; @throws InputError "--name: must be a number, got 'x'".
  double number(const std::string& name, double fallback) const;
  /// The option's whole number, or `fallback` if it is absent; outside [lo, hi] it is bad input.
  long integer(const std::string& name, long fallback, long lo = LONG_MIN, long hi = LONG_MAX) const;
  /// Positional arguments, in order.
  const std::vector<std::string>& positional() const { return m_positional; }

 private:
  friend class ArgParser;
  std::map<std::string, std::vector<std::string>> m_values;
  std::vector<std::string> m_positional;
};

class ArgParser {
 public:
  /// `command` e.g. "simulate"; `usage` the synopsis line; `about` one paragraph.
  ArgParser(std::string command, std::string usage, std::string about);

  void option(const std::string& name, const std::string& valueName, const std::string& help,
              bool repeatable = false);
  void flag(const std::string& name, const std::string& help);
  /// Allows `count` positional arguments (exactly), described by `name`.
  void positional(const std::string& name, const std::string& help);

  /// Parses args (without the program and command names). --help is handled by the caller
  /// through wantsHelp(). @throws InputError on unknown options, missing values, extra arguments.
  ParsedArgs parse(const std::vector<std::string>& args) const;
  static bool wantsHelp(const std::vector<std::string>& args);
  std::string help() const;

 private:
  struct Spec {
    std::string name, valueName, help;
    bool takesValue, repeatable;
  };
  const Spec* find(const std::string& name) const;

  std::string m_command, m_usage, m_about;
  std::vector<Spec> m_specs;
  std::vector<std::pair<std::string, std::string>> m_positionals;
};

}  // namespace leggen::cli
