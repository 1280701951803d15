#include "leggen/run/champion_file.h"

#include <gtest/gtest.h>

#include <string>

#include "io/json_archive.h"
#include "test_support.h"

namespace leggen {
namespace {

// A champion file as the runs write it, to change one field of.
io::Json shippedChampion() {
  return io::readJsonFile(testing::repoPath("docs/results/tetra_l3j_angles_seed1/cmaes/champion.json"));
}

TEST(ChampionFileTest, TextAndFileReadTheSameAndSaveAsTheyRead) {
  const std::string path = testing::repoPath("docs/results/tetra_l3j_angles_seed1/cmaes/champion.json");
  const ChampionFile file = readChampionFile(path);
  const ChampionFile text = parseChampionFile(testing::readFile(path), path);
  const RobotModel model = buildRobotModel(file.setup.robot, path);
  const GenomeLayout layout = genomeLayout(file.setup.method, file.setup.pattern, model, file.setup.params);
  EXPECT_EQ(championToJsonText(text, layout), championToJsonText(file, layout));
  EXPECT_EQ(championToJsonText(parseChampionFile(championToJsonText(file, layout), "saved"), layout),
            championToJsonText(file, layout));
}

// Found by fuzz/champion_fuzzer: a "schema" that is not a string escaped as nlohmann/json's
// type_error instead of an InputError.
TEST(ChampionFileTest, ASchemaThatIsNoStringIsNoChampionFile) {
  io::Json j = shippedChampion();
  j["schema"] = io::Json::object();
  EXPECT_EQ(testing::inputErrorOf([&] { parseChampionFile(j.dump(), "c.json"); }),
            "c.json: schema: must be \"leggen.champion/1\" (a champion file)");
}

// A generation beyond an int was converted from a double (undefined behaviour, UBSan's
// float-cast-overflow); a negative index or seed wrapped around.
TEST(ChampionFileTest, AnImpossibleCountIsRefused) {
  io::Json j = shippedChampion();
  j["generation"] = 1e300;
  EXPECT_EQ(testing::inputErrorOf([&] { parseChampionFile(j.dump(), "c.json"); }),
            "c.json: not a complete champion file: generation: must be a whole number within [-2147483648, "
            "2147483647], got 1e+300");
  j = shippedChampion();
  j["index"] = -1;
  EXPECT_EQ(testing::inputErrorOf([&] { parseChampionFile(j.dump(), "c.json"); }),
            "c.json: not a complete champion file: index: must be a whole number within [0, "
            "18446744073709551615], got -1");
  j = shippedChampion();
  j["seed"] = true;
  EXPECT_EQ(testing::inputErrorOf([&] { parseChampionFile(j.dump(), "c.json"); }),
            "c.json: not a complete champion file: seed: must be a whole number within [0, "
            "18446744073709551615], got true");
}

}  // namespace
}  // namespace leggen
