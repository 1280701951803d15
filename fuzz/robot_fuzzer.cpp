// The robot file (docs/robot-file.md): readRobotSpec on the input as a file, buildRobotModel on
// what it read, and parseRobot on the same text. Only InputError may escape. A file that loads
// must also agree with parseRobot, and save (robotToJsonText) as text that loads back as itself.
#include <cstdint>
#include <optional>

#include "fuzz_support.h"
#include "leggen/robot/robot_model.h"

using namespace leggen;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::textOf(data, size);
  const std::string path = fuzz::scratchDir() + "/robot.json";
  fuzz::writeFile(path, text);

  std::optional<RobotSpec> spec;
  std::optional<RobotModel> model;
  if (fuzz::allowOnly("readRobotSpec", [&] { spec = readRobotSpec(path); }))
    fuzz::allowOnly("buildRobotModel", [&] { model = buildRobotModel(*spec, path); });
  std::optional<RobotModel> parsed;
  fuzz::allowOnly("parseRobot", [&] { parsed = parseRobot(text, path); });
  if (model.has_value() != parsed.has_value())
    fuzz::fail("loading the file and parseRobot on its text disagree on whether it is a robot");
  if (!model) return 0;

  if (model->legCount() != spec->legs.count) fuzz::fail("the model has another number of legs than its file");
  const std::string saved = robotToJsonText(model->spec());
  if (robotToJsonText(parsed->spec()) != saved) fuzz::fail("the file and parseRobot read different robots");
  std::optional<RobotModel> back;
  if (!fuzz::allowOnly("parseRobot (of the saved robot)", [&] { back = parseRobot(saved, "saved"); }))
    fuzz::fail("a robot that loads saves as a file that does not:\n" + saved);
  if (robotToJsonText(back->spec()) != saved) fuzz::fail("a saved robot reads back as another:\n" + saved);
  return 0;
}
