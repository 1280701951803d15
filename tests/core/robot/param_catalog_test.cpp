#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "leggen/common/error.h"
#include "leggen/robot/param_catalog.h"
#include "leggen/robot/params.h"
#include "test_support.h"

namespace leggen {
namespace {

using ::testing::ElementsAre;
using Json = nlohmann::ordered_json;

// The catalog holds every field the parameter file holds, once each, in the file's order, with
// the default the file writer writes.
TEST(ParamCatalogTest, ListsEveryFieldOfTheFileWithItsDefault) {
  const Json file = Json::parse(paramsToJsonText(defaultParams()));
  std::vector<std::string> fileKeys;
  for (const auto& section : file.items()) {
    if (section.key() == "schema") continue;
    for (const auto& field : section.value().items()) {
      fileKeys.push_back(section.key() + "." + field.key());
      const ParamInfo* info = findParam(fileKeys.back());
      ASSERT_NE(info, nullptr) << fileKeys.back();
      EXPECT_EQ(info->defaultText, field.value().dump()) << fileKeys.back();
      EXPECT_FALSE(info->help.empty()) << fileKeys.back();
    }
  }
  std::vector<std::string> catalogKeys;
  for (const ParamInfo& p : paramCatalog()) catalogKeys.push_back(p.key);
  EXPECT_EQ(catalogKeys, fileKeys);
}

// Figures taken from the parameter file's documentation, by hand.
TEST(ParamCatalogTest, NamesKindsRangesUnitsAndDefaults) {
  const ParamInfo& population = paramInfo("ga.population");
  EXPECT_EQ(population.kind, ParamInfo::Kind::Integer);
  EXPECT_EQ(population.min, 1.0);
  EXPECT_EQ(population.defaultValue, 50.0);
  const ParamInfo& sigma = paramInfo("cmaes.sigma0");
  EXPECT_EQ(sigma.kind, ParamInfo::Kind::Number);
  EXPECT_EQ(sigma.min, 0.0);
  EXPECT_TRUE(sigma.minOpen);
  EXPECT_EQ(sigma.max, 0.5);
  EXPECT_FALSE(sigma.maxOpen);
  EXPECT_EQ(sigma.defaultValue, 0.3);
  EXPECT_EQ(describeValues(sigma), "within (0, 0.5]");
  const ParamInfo& time = paramInfo("walk.time");
  EXPECT_EQ(time.unit, "s");
  EXPECT_EQ(time.max, 86400.0);
  EXPECT_EQ(time.defaultValue, 60.0);
  const ParamInfo& stiffness = paramInfo("physics.contact_stiffness");
  EXPECT_EQ(describeValues(stiffness), "within (0, 1e+12] N/m");
  EXPECT_EQ(stiffness.max, 1e12);
  EXPECT_TRUE(stiffness.minOpen);
  const ParamInfo& rule = paramInfo("gait.speed_rule");
  EXPECT_EQ(rule.kind, ParamInfo::Kind::Choice);
  EXPECT_THAT(rule.choices, ElementsAre("paper", "servo_fraction"));
  EXPECT_EQ(rule.defaultText, "\"paper\"");
  EXPECT_EQ(describeValues(rule), "paper or servo_fraction");
  EXPECT_EQ(describeValues(paramInfo("physics.stepper")), "step or quickstep");
  const ParamInfo& elitism = paramInfo("ga.elitism");
  EXPECT_EQ(elitism.kind, ParamInfo::Kind::Flag);
  EXPECT_EQ(elitism.defaultText, "true");
  EXPECT_EQ(describeValues(paramInfo("physics.max_contacts")), "a whole number within [1, 8]");
  EXPECT_EQ(findParam("ga.populaton"), nullptr);
}

// The catalog's range is the one --set enforces: each finite bound is accepted when closed and
// refused when open, and a value just beyond it is refused.
TEST(ParamCatalogTest, RangesAreTheOnesTheReaderEnforces) {
  auto accepts = [](const ParamInfo& p, double v) {
    Params params = defaultParams();
    try {
      applyOverride(params, p.key + "=" + Json(v).dump());
      return true;
    } catch (const InputError&) {
      return false;
    }
  };
  int bounds = 0;
  for (const ParamInfo& p : paramCatalog()) {
    if (p.kind != ParamInfo::Kind::Number && p.kind != ParamInfo::Kind::Integer) continue;
    const double beyond = p.kind == ParamInfo::Kind::Integer ? 1.0 : 1e-9 * std::max(1.0, std::abs(p.max));
    if (std::isfinite(p.min)) {
      EXPECT_EQ(accepts(p, p.min), !p.minOpen) << p.key << " at its min " << p.min;
      EXPECT_FALSE(accepts(p, p.min - std::max(beyond, 1e-9 * std::abs(p.min)))) << p.key;
      ++bounds;
    }
    if (std::isfinite(p.max)) {
      EXPECT_EQ(accepts(p, p.max), !p.maxOpen) << p.key << " at its max " << p.max;
      EXPECT_FALSE(accepts(p, p.max + beyond)) << p.key;
      ++bounds;
    }
  }
  EXPECT_GT(bounds, 30);
}

TEST(ParamCatalogTest, SuggestsWhatATypoMeant) {
  EXPECT_THAT(similarParams("ga.populaton"), ElementsAre("ga.population"));
  EXPECT_THAT(similarParams("walk.tme"), ElementsAre("walk.time"));
  // Same name, other section: after the close spellings.
  const std::vector<std::string> sigma = similarParams("ga.sigma0");
  EXPECT_THAT(sigma, ElementsAre("cmaes.sigma0"));
  EXPECT_TRUE(similarParams("nothing.like_it").empty());
}

// Found by fuzz/set_override_fuzzer: every unknown key was compared letter by letter with every
// parameter, so a --set of a few megabytes took seconds (and minutes under the sanitizers).
TEST(ParamCatalogTest, ALongUnknownKeyIsAnsweredAtOnce) {
  const std::string key = std::string(1 << 22, 'x') + ".time";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THAT(similarParams(key), ElementsAre("walk.time"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(500));
}

// Every parameter is documented in docs/params-file.md, in its section's table.
TEST(ParamCatalogTest, EveryParameterIsInTheParameterFileDocs) {
  const std::string doc = testing::readFile(testing::repoPath("docs/params-file.md"));
  ASSERT_FALSE(doc.empty());
  for (const ParamInfo& p : paramCatalog()) {
    const std::string section = p.key.substr(0, p.key.find('.'));
    const std::string name = p.key.substr(p.key.find('.') + 1);
    const auto start = doc.find("## `" + section + "`");
    ASSERT_NE(start, std::string::npos) << section;
    const auto end = doc.find("\n## ", start + 1);
    const std::string part = doc.substr(start, end == std::string::npos ? std::string::npos : end - start);
    EXPECT_NE(part.find("`" + name + "`"), std::string::npos) << p.key << " is not in docs/params-file.md";
  }
}

}  // namespace
}  // namespace leggen
