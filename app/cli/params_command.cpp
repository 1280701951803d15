#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/setup.h"
#include "leggen/robot/param_catalog.h"
#include "leggen/robot/params.h"

namespace leggen::cli {
namespace {

const char* kindName(ParamInfo::Kind kind) {
  switch (kind) {
    case ParamInfo::Kind::Number: return "number";
    case ParamInfo::Kind::Integer: return "integer";
    case ParamInfo::Kind::Flag: return "flag";
    case ParamInfo::Kind::Choice: return "choice";
  }
  return "number";
}

// A parameter's value in `params`, as JSON text: through the file writer, so it reads as a file would.
std::string valueText(const nlohmann::ordered_json& file, const std::string& key) {
  const auto dot = key.find('.');
  return file.at(key.substr(0, dot)).at(key.substr(dot + 1)).dump();
}

}  // namespace

int paramsCommand(const Args& rawArgs) {
  ArgParser parser("params", "[--params FILE] [--set KEY=VALUE ...] [--json]",
                   "Lists every run parameter: its value (the built-in default, or what FILE and\n"
                   "the overrides make it), its default, the values it may take and what it means.\n"
                   "The same keys go into parameter files (docs/params-file.md) and --set.");
  parser.option("params", "FILE", "Parameter file whose values to show.");
  parser.option("set", "KEY=VALUE", "Override a parameter, as for evolve.", true);
  parser.flag("json", "Print the list as JSON.");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  Params params = args.has("params") ? loadParams(args.value("params")) : defaultParams();
  for (const std::string& assignment : args.all("set")) applyOverride(params, assignment);
  checkParams(params, args.has("params") ? args.value("params") : "the overrides");
  const auto file = nlohmann::ordered_json::parse(paramsToJsonText(params));
  if (args.has("json")) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const ParamInfo& p : paramCatalog()) {
      nlohmann::ordered_json one = {{"key", p.key},
                                    {"kind", kindName(p.kind)},
                                    {"value", nlohmann::ordered_json::parse(valueText(file, p.key))},
                                    {"default", nlohmann::ordered_json::parse(p.defaultText)},
                                    {"allowed", describeValues(p)},
                                    {"unit", p.unit},
                                    {"help", p.help}};
      if (p.kind == ParamInfo::Kind::Choice) one["choices"] = p.choices;
      out.push_back(std::move(one));
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("%-30s %-16s %-16s %s\n", "parameter", "value", "default", "allowed — meaning");
  for (const ParamInfo& p : paramCatalog()) {
    const std::string value = valueText(file, p.key);
    std::printf("%-30s %-16s %-16s %s — %s\n", p.key.c_str(), value.c_str(),
                value == p.defaultText ? "" : p.defaultText.c_str(), describeValues(p).c_str(),
                p.help.c_str());
  }
  return 0;
}

}  // namespace leggen::cli
