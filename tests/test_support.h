// Helpers shared by the tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "leggen/common/error.h"
#include "leggen/robot/robot_model.h"

namespace leggen::testing {

/// A path inside the repository (tests run with the repository as working directory, but do
/// not rely on it).
inline std::string repoPath(const std::string& relative) {
  return std::string(LEG_SOURCE_DIR) + "/" + relative;
}

/// What freshDir leaves at its path: nothing (for code that makes the folder itself) or an empty
/// folder.
enum class FreshDir { Absent, Empty };

/// The path ::testing::TempDir()/leggen_<name>, rid of whatever an earlier test left there, and
/// made as an empty folder if `state` says so. CTest runs every test in a process of its own and
/// several at once: `name` must be unique among all the tests (prefix it with the test's area).
inline std::string freshDir(const std::string& name, FreshDir state) {
  const std::string dir = ::testing::TempDir() + "/leggen_" + name;
  std::filesystem::remove_all(dir);
  if (state == FreshDir::Empty) std::filesystem::create_directories(dir);
  return dir;
}

/// The bytes of a file (empty when it cannot be read).
inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The paper robots, as file names under robots/.
inline const char* const kPaperRobots[] = {"hexa_l3j", "hexa_l2j", "tetra_l3j", "tetra_l2j"};

/// The robot robots/<name>.json of the repository.
inline RobotModel paperRobot(const std::string& name) {
  return loadRobot(repoPath("robots/" + name + ".json"));
}

/// Runs `f`, expects an InputError, and returns its message (empty if none was thrown).
inline std::string inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

/// The cells of every line of a CSV file without quoted fields, read here independently of the
/// program's own readers (empty when the file does not exist).
inline std::vector<std::vector<std::string>> readCsvCells(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    rows.push_back(std::move(cells));
  }
  return rows;
}

/// A run folder's generations.csv without its last column (elapsed seconds: wall time, not a
/// result), for comparing two runs.
inline std::string generationsWithoutTime(const std::filesystem::path& dir) {
  std::string out;
  for (auto row : readCsvCells((dir / "generations.csv").string())) {
    row.pop_back();
    for (const std::string& cell : row) out += cell + ",";
    out += "\n";
  }
  return out;
}

}  // namespace leggen::testing
