// leggen-cli's commands. Each takes its arguments (after the command name) and returns the exit
// status: 0 success, 1 failure, 2 bad input. InputError escaping a command means status 2.
#pragma once

#include <string>
#include <vector>

namespace leggen::cli {

using Args = std::vector<std::string>;

int simulateCommand(const Args& args);
int validateCommand(const Args& args);
int genomeCommand(const Args& args);
int evolveCommand(const Args& args);
int resumeCommand(const Args& args);
int replayCommand(const Args& args);
int workerCommand(const Args& args);
int batchCommand(const Args& args);
int reportCommand(const Args& args);
int benchCommand(const Args& args);
int verifyCommand(const Args& args);
int paramsCommand(const Args& args);
int soakCommand(const Args& args);
int exportCommand(const Args& args);
int robustnessCommand(const Args& args);

}  // namespace leggen::cli
