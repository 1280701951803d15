// Compact binary messages for walks that cross between processes of a cluster job (the MPI back
// end): a walk (its setup's id and its genes) and its result. Doubles travel as their 8 bytes,
// so they arrive exactly; integers are little-endian as on every machine we run on (x86-64,
// aarch64). Setups travel once per walker as the worker protocol's text (worker_protocol.h).
//   walk:   u64 setup id, u32 gene count, f64 genes...
//   result: u8 outcome, f64 distance, instability, contacts, fitness, simulated time,
//           i64 samples, u32 reason length, reason bytes
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "leggen/run/evaluator.h"
#include "leggen/sim/walk.h"

namespace leggen {

std::string encodeWalkMessage(std::uint64_t setupId, const std::vector<double>& genes);
/// @throws std::runtime_error if the bytes are not a walk message.
void decodeWalkMessage(const std::string& bytes, std::uint64_t& setupId, std::vector<double>& genes);

std::string encodeResultMessage(const WalkResult& result);
/// @throws std::runtime_error if the bytes are not a result message.
WalkResult decodeResultMessage(const std::string& bytes);

/// A setup as text (the worker protocol's setup line, doubles in their shortest exact form).
std::string encodeSetupMessage(const WalkSetup& setup);
/// @throws InputError if the text is not a valid setup.
WalkSetup decodeSetupMessage(const std::string& text);

/// The result given to a walk that could not be run.
WalkResult crashedWalkResult(const std::string& reason, double failureFitness);

}  // namespace leggen
