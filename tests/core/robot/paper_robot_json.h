// A paper robot's file as JSON, for tests that edit a field and read it back.
#pragma once

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace leggen::testing {

inline nlohmann::ordered_json paperRobotJson(const char* name) {
  std::ifstream in(repoPath(std::string("robots/") + name + ".json"));
  return nlohmann::ordered_json::parse(in);
}

}  // namespace leggen::testing
