// Comparing two batch folders the way a user would trust them to be the same batch: every run
// folder's files byte for byte, apart from what records wall-clock time (the elapsed seconds of
// generations.csv and checkpoint.json, and the size and hash of generations.csv that the
// checkpoint vouches for, which hold those seconds).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace leggen::testing {

/// The number of rows of the longest generations.csv under `dir` (0 if none yet): how far the
/// furthest run of a batch being written has come (for tests that kill it part-way).
inline std::size_t mostGenerations(const std::filesystem::path& dir) {
  std::size_t most = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir, error))
    if (entry.path().filename() == "generations.csv")
      most = std::max(most, readCsvCells(entry.path().string()).size());
  return most;
}

/// The tiny experiment set of the batch tests: TetraL2J angles trot and ellipse walk (two setups
/// a worker walks for, the second with walks of its own length), `seeds` seeds, `generations`
/// generations of 6, 2 s walks, the reference check at 2 steps; written to TempDir()/NAME.json.
inline std::string writeTinyBatchSet(const std::string& name, int generations, int seeds = 2) {
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / (name + ".json");
  std::ofstream(file) << R"({"schema": "leggen.experiments/1", "name": "tiny", "seeds": )" << seeds
                      << R"(, "set": {"ga.population": 6, "ga.generations": )" << generations
                      << R"(, "walk.time": 2, "verify.time_step": 0.005, "verify.steps": 2},
    "experiments": [
      {"label": "angles", "robot": ")"
                      << repoPath("robots/tetra_l2j.json") << R"(", "method": "angles"},
      {"label": "ellipse", "robot": ")"
                      << repoPath("robots/tetra_l2j.json")
                      << R"(", "method": "ellipse", "pattern": "walk", "set": {"walk.time": 1.5}}]})";
  return file.string();
}

/// A checkpoint without what depends on the wall clock.
inline nlohmann::json checkpointWithoutTime(const std::filesystem::path& file) {
  nlohmann::json j = nlohmann::json::parse(readFile(file), nullptr, false);
  if (!j.is_object()) return j;
  j.erase("elapsed_s");
  if (j.contains("files")) j["files"].erase("generations.csv");
  if (j.contains("sha256")) j["sha256"].erase("generations.csv");
  return j;
}

/// Every file under `expected` and `actual` (relative paths), the same set, and each the same
/// bytes (generations.csv and checkpoint.json without their wall-clock parts).
inline void expectSameBatchFolders(const std::filesystem::path& expected,
                                   const std::filesystem::path& actual) {
  namespace fs = std::filesystem;
  const auto filesUnder = [](const fs::path& root) {
    std::set<std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(root))
      if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), root).string());
    return files;
  };
  const std::set<std::string> files = filesUnder(expected);
  ASSERT_FALSE(files.empty()) << expected;
  EXPECT_EQ(files, filesUnder(actual)) << expected << " against " << actual;
  for (const std::string& file : files) {
    const fs::path a = expected / file, b = actual / file;
    const std::string name = a.filename().string();
    if (name == "generations.csv")
      EXPECT_EQ(generationsWithoutTime(a.parent_path()), generationsWithoutTime(b.parent_path())) << file;
    else if (name == "checkpoint.json")
      EXPECT_EQ(checkpointWithoutTime(a), checkpointWithoutTime(b)) << file;
    else
      EXPECT_EQ(readFile(a), readFile(b)) << file;
  }
}

}  // namespace leggen::testing
