// The champion file (docs/run-folder.md): parseChampionFile (readChampionFile's text form) on the
// input, which reads the robot, the parameters, the figures, the reference check and the genes.
// Only InputError may escape. A champion that loads must save (championToJsonText) as text that
// loads back as the same champion.
#include <cstdint>
#include <optional>

#include "fuzz_support.h"
#include "leggen/control/gait.h"
#include "leggen/run/champion_file.h"

using namespace leggen;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::textOf(data, size);
  std::optional<ChampionFile> champion;
  if (!fuzz::allowOnly("parseChampionFile", [&] { champion = parseChampionFile(text, "champion.json"); }))
    return 0;

  const RobotModel model = buildRobotModel(champion->setup.robot, "champion.json");
  const GenomeLayout layout =
      genomeLayout(champion->setup.method, champion->setup.pattern, model, champion->setup.params);
  if (champion->genes.size() != layout.size()) fuzz::fail("a champion's genes do not fill its genome layout");
  const std::string saved = championToJsonText(*champion, layout);
  std::optional<ChampionFile> back;
  if (!fuzz::allowOnly("parseChampionFile (of the saved champion)",
                       [&] { back = parseChampionFile(saved, "saved"); }))
    fuzz::fail("a champion that loads saves as a file that does not:\n" + saved);
  if (championToJsonText(*back, layout) != saved)
    fuzz::fail("a saved champion reads back as another:\n" + saved);
  return 0;
}
