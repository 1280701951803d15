#include <map>
#include <memory>

#include "io/json_archive.h"
#include "leggen/run/evaluator.h"
#include "run/line_io.h"
#include "run/worker_protocol.h"

namespace leggen {
namespace {

struct KnownSetup {
  WalkSetup setup;
  RobotModel model;
};

}  // namespace

int runWorkerLoop(int inFd, int outFd) {
  std::string pending, line;
  // Every setup this worker was sent, by id: a batch sends one per experiment, a few KB each.
  std::map<std::size_t, std::unique_ptr<KnownSetup>> setups;
  while (run::readLine(inFd, pending, line)) {
    if (!run::isJobLine(line)) {
      try {
        const std::size_t id = run::setupIdOf(line);
        WalkSetup setup = run::decodeSetup(line);
        RobotModel model = buildRobotModel(setup.robot, setup.robotSource);
        setups[id] = std::make_unique<KnownSetup>(KnownSetup{std::move(setup), std::move(model)});
      } catch (const std::exception& e) {
        io::Json reply;
        reply["error"] = e.what();
        if (!run::writeAll(outFd, reply.dump() + "\n")) return 1;
        continue;
      }
      if (!run::writeAll(outFd, "{\"ready\":true}\n")) return 1;
      continue;
    }
    WalkResult result;
    std::size_t id = 0;
    try {
      id = run::setupIdOf(line);
      const auto known = setups.find(id);
      if (known == setups.end())
        throw std::runtime_error("no setup " + std::to_string(id) + " was sent before the walk");
      const KnownSetup& s = *known->second;
      result = scoreWalk(s.model, s.setup, run::decodeJob(line));
    } catch (const std::exception& e) {
      const auto known = setups.find(id);
      result =
          run::crashedWalk(std::string("the walk could not run: ") + e.what(),
                           known == setups.end() ? 0.0 : known->second->setup.params.walk.failureFitness);
    }
    if (!run::writeAll(outFd, run::encodeResult(result))) return 1;
  }
  return 0;
}

}  // namespace leggen
