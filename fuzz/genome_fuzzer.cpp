// The genome file (docs/genome-file.md): parseGenomeFile (readGenomeFile's text form) on the
// input, then genesInLayout against the genome layout of its method and pattern on one of the
// shipped robots (the one it names, else the first). Only InputError may escape. Genes that fit
// the layout must save (genomeToJsonText) as a genome file that reads back as the same genes.
#include <cstdint>
#include <optional>
#include <vector>

#include "fuzz_support.h"
#include "leggen/control/gait.h"
#include "leggen/control/genome_file.h"
#include "leggen/robot/params.h"
#include "leggen/robot/robot_model.h"

using namespace leggen;

namespace {

const std::vector<RobotModel>& shippedRobots() {
  static const std::vector<RobotModel> robots = [] {
    std::vector<RobotModel> out;
    for (const char* name : {"tetra_l3j", "tetra_l2j", "hexa_l3j", "hexa_l2j"})
      out.push_back(loadRobot(std::string(LEG_SOURCE_DIR) + "/robots/" + name + ".json"));
    return out;
  }();
  return robots;
}

const RobotModel& robotNamed(const std::string& name) {
  for (const RobotModel& r : shippedRobots())
    if (r.name() == name) return r;
  return shippedRobots().front();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::textOf(data, size);
  std::optional<GenomeFile> file;
  if (!fuzz::allowOnly("parseGenomeFile", [&] { file = parseGenomeFile(text, "genome.json"); })) return 0;

  const RobotModel& robot = robotNamed(file->robot);
  const Params params = defaultParams();
  GenomeLayout layout;
  if (!fuzz::allowOnly("genomeLayout",
                       [&] { layout = genomeLayout(file->method, file->pattern, robot, params); }))
    return 0;
  std::vector<double> genes;
  if (!fuzz::allowOnly("genesInLayout", [&] { genes = genesInLayout(*file, layout, "genome.json"); }))
    return 0;
  if (genes.size() != layout.size())
    fuzz::fail("genesInLayout gave another number of genes than the layout's");

  const std::string saved = genomeToJsonText(robot.name(), file->method, file->pattern, layout, genes);
  std::optional<GenomeFile> back;
  std::vector<double> backGenes;
  if (!fuzz::allowOnly("parseGenomeFile (of the saved genome)", [&] {
        back = parseGenomeFile(saved, "saved");
        backGenes = genesInLayout(*back, layout, "saved");
      }))
    fuzz::fail("a genome that fits saves as one that does not:\n" + saved);
  if (backGenes != genes) fuzz::fail("a saved genome reads back as other genes:\n" + saved);
  return 0;
}
