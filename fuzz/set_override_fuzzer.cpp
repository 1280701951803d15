// Command-line overrides (`--set section.key=value`): each line of the input is one assignment,
// applied in turn with applyOverride to the default parameters, then checkParams on the result.
// Only InputError may escape. Parameters that pass checkParams must save as a parameter file that
// loads back as the same.
#include <cstdint>
#include <optional>

#include "fuzz_support.h"
#include "leggen/robot/params.h"

using namespace leggen;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::textOf(data, size);
  Params params = defaultParams();
  for (std::string_view line : fuzz::splitAt(text, "\n"))
    fuzz::allowOnly("applyOverride", [&] { applyOverride(params, std::string(line)); });
  if (!fuzz::allowOnly("checkParams", [&] { checkParams(params, "overrides"); })) return 0;
  const std::string saved = paramsToJsonText(params);
  std::optional<Params> back;
  if (!fuzz::allowOnly("parseParams (of the overridden parameters)",
                       [&] { back = parseParams(saved, "saved"); }))
    fuzz::fail("overridden parameters save as a file that does not load:\n" + saved);
  if (paramsToJsonText(*back) != saved) fuzz::fail("overridden parameters read back as others:\n" + saved);
  return 0;
}
