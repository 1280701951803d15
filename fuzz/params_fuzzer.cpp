// The parameter file (docs/params-file.md): parseParams on the input. Only InputError may escape.
// Parameters that load must save (paramsToJsonText) as text that loads back as the same.
#include <cstdint>
#include <optional>

#include "fuzz_support.h"
#include "leggen/robot/params.h"

using namespace leggen;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::textOf(data, size);
  std::optional<Params> params;
  if (!fuzz::allowOnly("parseParams", [&] { params = parseParams(text, "params.json"); })) return 0;
  const std::string saved = paramsToJsonText(*params);
  std::optional<Params> back;
  if (!fuzz::allowOnly("parseParams (of the saved parameters)", [&] { back = parseParams(saved, "saved"); }))
    fuzz::fail("parameters that load save as a file that does not:\n" + saved);
  if (paramsToJsonText(*back) != saved) fuzz::fail("saved parameters read back as others:\n" + saved);
  return 0;
}
