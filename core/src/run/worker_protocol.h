// The line protocol between a coordinating process and its walk workers (JSON, one message per
// line). Doubles are written in their shortest round-trip form, so results cross processes
// bit-exactly.
//   coordinator -> worker: setup  {"robot": {...}, "robot_source": "...", "params": {...},
//                                  "method": "angles", "pattern": "trot"}
//   worker -> coordinator: ready  {"ready": true}   or   {"error": "message"}
//   coordinator -> worker: job    {"genes": [ ... ]}
//   worker -> coordinator: result {"outcome": "completed", "reason": "", "distance": ..., ...}
#pragma once

#include <string>
#include <vector>

#include "leggen/run/evaluator.h"

namespace leggen::run {

std::string encodeSetup(const WalkSetup& setup);
/// @throws InputError if the setup is malformed or invalid.
WalkSetup decodeSetup(const std::string& line);

std::string encodeJob(const std::vector<double>& genes);
/// @throws std::runtime_error if the line is not a job (a list of numbers under "genes").
std::vector<double> decodeJob(const std::string& line);

std::string encodeResult(const WalkResult& result);
/// @throws std::runtime_error if the line is not a result (every field, of its type, and a known
/// outcome).
WalkResult decodeResult(const std::string& line);

/// The result given to a walk that could not be run.
WalkResult crashedWalk(const std::string& reason, double failureFitness);

}  // namespace leggen::run
