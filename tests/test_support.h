// Helpers shared by the tests.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "leggen/error.h"

namespace leggen::testing {

/// A path inside the repository (tests run with the repository as working directory, but do
/// not rely on it).
inline std::string repoPath(const std::string& relative) {
  return std::string(LEG_SOURCE_DIR) + "/" + relative;
}

/// The paper robots, as file names under robots/.
inline const char* const kPaperRobots[] = {"hexa_l3j", "hexa_l2j", "tetra_l3j", "tetra_l2j"};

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

}  // namespace leggen::testing
