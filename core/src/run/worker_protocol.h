// The line protocol between a coordinating process and its walk workers (JSON, one message per
// line). Doubles are written in their shortest round-trip form, so results cross processes
// bit-exactly.
//   coordinator -> worker: setup  {"robot": {...}, "robot_source": "...", "params": {...},
//                                  "method": "angles", "pattern": "trot", "setup_id": 3}
//   worker -> coordinator: ready  {"ready": true}   or   {"error": "message"}
//   coordinator -> worker: job    {"genes": [ ... ], "setup_id": 3}
//   worker -> coordinator: result {"outcome": "completed", "reason": "", "distance": ..., ...}
// A worker keeps every setup it was sent under its id (absent: 0), so one worker walks for many
// runs; the coordinator sends a setup to a worker once, before its first walk for it.
#pragma once

#include <string>
#include <vector>

#include "leggen/run/evaluator.h"

namespace leggen::run {

std::string encodeSetup(const WalkSetup& setup);
/// @throws InputError if the setup is malformed or invalid.
WalkSetup decodeSetup(const std::string& line);

/// A setup with its id (the id is left out when 0, which gives encodeSetup(setup)'s line).
std::string encodeSetup(const WalkSetup& setup, std::size_t id);
/// The id of a setup or job line (0 when it names none). @throws std::runtime_error if the id
/// is not a whole number.
std::size_t setupIdOf(const std::string& line);
/// Whether a line from the coordinator is a job (else it is a setup).
bool isJobLine(const std::string& line);

std::string encodeJob(const std::vector<double>& genes);
std::string encodeJob(const std::vector<double>& genes, std::size_t setupId);
/// @throws std::runtime_error if the line is not a job (a list of numbers under "genes").
std::vector<double> decodeJob(const std::string& line);

std::string encodeResult(const WalkResult& result);
/// @throws std::runtime_error if the line is not a result (every field, of its type, and a known
/// outcome).
WalkResult decodeResult(const std::string& line);

/// The result given to a walk that could not be run.
WalkResult crashedWalk(const std::string& reason, double failureFitness);

}  // namespace leggen::run
