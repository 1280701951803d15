// The run parameters as data: every key of the parameter file with its kind, range, unit,
// default and help, taken from the same field list the reader checks files against. Forms
// (the workbench's Evolution panel), `leggen-cli params` and the messages of `--set` read
// parameters from here instead of restating them.
#pragma once

#include <string>
#include <vector>

namespace leggen {

struct ParamInfo {
  enum class Kind { Number, Integer, Flag, Choice };

  std::string key;  ///< "ga.population", as in the file and in --set
  Kind kind = Kind::Number;
  double min = 0.0;  ///< the allowed range (Number, Integer); ±infinity when open-ended
  double max = 0.0;
  bool minOpen = false;  ///< min itself is not allowed
  bool maxOpen = false;
  std::string unit;                  ///< "s", "N/m", ... or empty
  std::vector<std::string> choices;  ///< the names a Choice takes
  std::string defaultText;           ///< the built-in default as JSON ("50", "\"paper\"", "true")
  double defaultValue = 0.0;         ///< the default of a Number, Integer (or Flag: 0 or 1)
  std::string help;                  ///< one sentence on what it means
};

/// Every parameter, in the order of the parameter file.
const std::vector<ParamInfo>& paramCatalog();
/// The parameter named `key`, or nullptr.
const ParamInfo* findParam(const std::string& key);
/// The parameter named `key`; it must exist (a programmer's error otherwise).
const ParamInfo& paramInfo(const std::string& key);
/// Keys a mistyped `key` may have meant: those within two edits of it, or with its name in
/// another section ("ga.sigma0" → "cmaes.sigma0"); best first.
std::vector<std::string> similarParams(const std::string& key);
/// The allowed values in words: "within [0, 1]", "> 0 s", "paper or servo_fraction", ...
std::string describeValues(const ParamInfo& info);

}  // namespace leggen
