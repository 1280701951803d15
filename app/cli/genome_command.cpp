#include <algorithm>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/setup.h"

namespace leggen::cli {

int genomeCommand(const Args& rawArgs) {
  ArgParser parser("genome", "--robot FILE --method M [--pattern P] [--json]",
                   "Prints the genome layout of a gait method for a robot: each gene's name,\n"
                   "bounds, unit and meaning, so genome files can be read and written by hand.");
  addWalkOptions(parser);
  parser.flag("json", "Print the layout as a JSON list.");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  const WalkFromFlags setup = loadWalkFromFlags(args);
  const GenomeLayout layout = genomeLayout(setup.method, setup.pattern, setup.robot, setup.params);
  if (args.has("json")) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const GeneInfo& g : layout)
      out.push_back({{"name", g.name}, {"lo", g.lo}, {"hi", g.hi}, {"unit", g.unit}, {"meaning", g.meaning}});
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::printf("%s, %s %s: %zu genes\n", setup.robot.name().c_str(), toString(setup.method).c_str(),
              toString(setup.pattern).c_str(), layout.size());
  int nameWidth = 16, unitWidth = 4;  // wide enough for the longest name (design genes are long)
  for (const GeneInfo& g : layout) {
    nameWidth = std::max(nameWidth, static_cast<int>(g.name.size()));
    unitWidth = std::max(unitWidth, static_cast<int>(g.unit.size()));
  }
  std::printf("%-*s %10s %10s  %-*s %s\n", nameWidth, "gene", "min", "max", unitWidth, "unit", "meaning");
  for (const GeneInfo& g : layout)
    std::printf("%-*s %10.4f %10.4f  %-*s %s\n", nameWidth, g.name.c_str(), g.lo, g.hi, unitWidth,
                g.unit.c_str(), g.meaning.c_str());
  return 0;
}

}  // namespace leggen::cli
