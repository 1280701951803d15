// The walk workers' line protocol (core/src/run/worker_protocol.h): the input as one line, given
// to each of decodeSetup (documented failure: InputError), decodeJob and decodeResult
// (std::runtime_error). Nothing else may escape. A message that decodes must encode as a line
// that decodes as the same message.
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "fuzz_support.h"
#include "run/worker_protocol.h"

using namespace leggen;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string line = fuzz::textOf(data, size);

  std::optional<WalkSetup> setup;
  if (fuzz::allowOnly("decodeSetup", [&] { setup = run::decodeSetup(line); })) {
    const std::string encoded = run::encodeSetup(*setup);
    std::optional<WalkSetup> back;
    if (!fuzz::allowOnly("decodeSetup (of the encoded setup)", [&] { back = run::decodeSetup(encoded); }))
      fuzz::fail("a setup that decodes encodes as a line that does not:\n" + encoded);
    if (run::encodeSetup(*back) != encoded) fuzz::fail("an encoded setup decodes as another:\n" + encoded);
  }

  std::vector<double> genes;
  if (fuzz::allowOnly<std::runtime_error>("decodeJob", [&] { genes = run::decodeJob(line); })) {
    const std::string encoded = run::encodeJob(genes);
    std::vector<double> back;
    if (!fuzz::allowOnly<std::runtime_error>("decodeJob (of the encoded job)",
                                             [&] { back = run::decodeJob(encoded); }))
      fuzz::fail("a job that decodes encodes as a line that does not:\n" + encoded);
    if (back != genes) fuzz::fail("an encoded job decodes as another:\n" + encoded);
  }

  WalkResult result;
  if (fuzz::allowOnly<std::runtime_error>("decodeResult", [&] { result = run::decodeResult(line); })) {
    const std::string encoded = run::encodeResult(result);
    WalkResult back;
    if (!fuzz::allowOnly<std::runtime_error>("decodeResult (of the encoded result)",
                                             [&] { back = run::decodeResult(encoded); }))
      fuzz::fail("a result that decodes encodes as a line that does not:\n" + encoded);
    if (run::encodeResult(back) != encoded) fuzz::fail("an encoded result decodes as another:\n" + encoded);
  }
  return 0;
}
