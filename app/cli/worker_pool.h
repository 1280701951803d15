// What evolve, resume and batch share about walk workers.
#pragma once

#include <string>
#include <vector>

#include "cli/args.h"
#include "leggen/run/evaluator.h"

namespace leggen::cli {

/// This program, started as `leggen-cli worker`, runs the walks.
std::vector<std::string> workerArgv();
/// --workers N (default: all cores), checked.
int workerCountFrom(const ParsedArgs& args);

}  // namespace leggen::cli
