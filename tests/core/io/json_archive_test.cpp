// The JSON field lists (core/src/io/json_archive.h): numbers and rules as messages print them,
// the strict reader (every problem, with its file and field path), the writer and its text, and
// the file readers' messages. Expected values are worked out by hand (the less obvious ones in
// the comments).
#include "io/json_archive.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "leggen/common/error.h"
#include "test_support.h"

namespace leggen {

// Prints a problem as its text when an expectation fails (found by argument-dependent lookup).
static void PrintTo(const InputProblem& p, std::ostream* out) {
  *out << "{file \"" << p.file << "\", field \"" << p.field << "\", message \"" << p.message << "\"}";
}

namespace {

using io::Json;
using io::JsonReader;
using io::Need;
using io::Rule;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::Not;

constexpr double kInf = std::numeric_limits<double>::infinity();
const char* const kFile = "robots/x.json";

enum class Gait { Trot, Walk };

// ---- formatNumber ------------------------------------------------------------------------------

// The fewest digits that read back as the same double: plain decimals for magnitudes from
// 0.0001 up to 1e7, as people write them in files and ranges; beyond, the shorter of the fixed
// and the scientific forms (std::to_chars without a format).
TEST(FormatNumberTest, ShortestTextThatReadsBackTheSame) {
  EXPECT_EQ(io::formatNumber(0.1), "0.1");
  EXPECT_EQ(io::formatNumber(-0.12), "-0.12");
  EXPECT_EQ(io::formatNumber(0.5), "0.5");
  // Whole numbers have no ".0".
  EXPECT_EQ(io::formatNumber(2.0), "2");
  EXPECT_EQ(io::formatNumber(0.0), "0");
  EXPECT_EQ(io::formatNumber(-0.0), "-0");
  EXPECT_EQ(io::formatNumber(100.0), "100");        // 3 characters against 5 ("1e+02")
  EXPECT_EQ(io::formatNumber(123456.0), "123456");  // 6 against 11 ("1.23456e+05")
  EXPECT_EQ(io::formatNumber(2147483647.0), "2147483647");
  EXPECT_EQ(io::formatNumber(-2147483648.0), "-2147483648");
  // Plain within [0.0001, 1e7) even where the scientific form is shorter.
  EXPECT_EQ(io::formatNumber(1e5), "100000");
  EXPECT_EQ(io::formatNumber(0.0005), "0.0005");
  EXPECT_EQ(io::formatNumber(1e-4), "0.0001");
  EXPECT_EQ(io::formatNumber(9999999.0), "9999999");
  // Beyond, the shorter form: 1e-07 (5) against 0.0000001 (9); the exponent has at least two
  // digits, as printf's %e.
  EXPECT_EQ(io::formatNumber(1e-7), "1e-07");
  EXPECT_EQ(io::formatNumber(9.9e-5), "9.9e-05");
  EXPECT_EQ(io::formatNumber(1e7), "1e+07");
  EXPECT_EQ(io::formatNumber(1e21), "1e+21");
  // 1/3 needs all 16 digits, and they read back exactly.
  EXPECT_EQ(io::formatNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(std::stod(io::formatNumber(1.0 / 3.0)), 1.0 / 3.0);
  for (double v : {0.1, 1e-7, 2.0 / 3.0, 6.02214076e23, -1.7976931348623157e308})
    EXPECT_EQ(std::stod(io::formatNumber(v)), v) << io::formatNumber(v);
}

TEST(FormatNumberTest, NonFiniteValuesHaveWords) {
  EXPECT_EQ(io::formatNumber(std::nan("")), "nan");
  EXPECT_EQ(io::formatNumber(kInf), "inf");
  EXPECT_EQ(io::formatNumber(-kInf), "-inf");
}

// ---- describeRule ------------------------------------------------------------------------------

// The library's own errors, met for real, as a user reads them; messages of other origins as
// they are.
TEST(DescribeJsonErrorTest, LibraryMessagesLoseTheirPrefixAndMissingKeysAreNamed) {
  const io::Json object = io::Json::parse(R"({"a": 1, "s": "x"})");
  try {
    (void)object.at("genes");
    FAIL() << "at() of a missing key did not throw";
  } catch (const std::exception& e) {
    EXPECT_EQ(io::describeJsonError(e), "no key 'genes'");
  }
  try {
    (void)object.at("s").get<double>();
    FAIL() << "a string read as a number did not throw";
  } catch (const std::exception& e) {
    EXPECT_EQ(io::describeJsonError(e), "s: type must be number, but is string");
  }
  const io::Json nested = io::Json::parse(R"({"reference": {"walks": [{"a": 1}]}})");
  try {
    (void)nested.at("reference").at("walks").at(0).at("figures");
    FAIL() << "at() of a missing key did not throw";
  } catch (const std::exception& e) {
    EXPECT_EQ(io::describeJsonError(e), "reference.walks[0]: no key 'figures'");
  }
  EXPECT_EQ(io::describeJsonError(std::runtime_error("key 'x' not found")), "no key 'x'");
  EXPECT_EQ(io::describeJsonError(std::runtime_error("the disk is full")), "the disk is full");
  EXPECT_EQ(io::describeJsonError(std::runtime_error("key '")), "key '");
}

TEST(DescribeRuleTest, EveryFormOfRule) {
  // Both bounds: an interval, brackets for closed ends, parentheses for open ones.
  EXPECT_EQ(io::describeRule(io::within(0, 1, "")), "within [0, 1]");
  EXPECT_EQ(io::describeRule(io::within(-0.5, 2.5, "m")), "within [-0.5, 2.5] m");
  EXPECT_EQ(io::describeRule(Rule{0, 86400, true, false, "s"}), "within (0, 86400] s");
  EXPECT_EQ(io::describeRule(Rule{0, 1, false, true, ""}), "within [0, 1)");
  EXPECT_EQ(io::describeRule(Rule{0, 1, true, true, "rad"}), "within (0, 1) rad");
  // A lower bound only.
  EXPECT_EQ(io::describeRule(io::positive("m")), "> 0 m");
  EXPECT_EQ(io::describeRule(io::atLeast(1, "")), ">= 1");
  EXPECT_EQ(io::describeRule(io::atLeast(0.25, "kg")), ">= 0.25 kg");
  // An upper bound only.
  EXPECT_EQ(io::describeRule(Rule{-kInf, 5, false, false, "rad/s"}), "<= 5 rad/s");
  EXPECT_EQ(io::describeRule(Rule{-kInf, 5, false, true, ""}), "< 5");
  // No bound: any finite number (a unit alone says nothing).
  EXPECT_EQ(io::describeRule(Rule{}), "a finite number");
  EXPECT_EQ(io::describeRule(Rule{-kInf, kInf, false, false, "m"}), "a finite number");
  // The bounds are written as formatNumber writes them.
  EXPECT_EQ(io::describeRule(io::within(1e-7, 1e5, "s")), "within [1e-07, 100000] s");
}

// ---- InputProblem and InputError (leggen/common/error.h) ----------------------------------------------

TEST(InputProblemTest, TextLeavesOutTheEmptyParts) {
  EXPECT_EQ((InputProblem{"robots/x.json", "legs.thigh.size[1]", "must be > 0 m, got -0.12"}).text(),
            "robots/x.json: legs.thigh.size[1]: must be > 0 m, got -0.12");
  EXPECT_EQ((InputProblem{"", "walk.time", "must be > 0 s, got 0"}).text(),
            "walk.time: must be > 0 s, got 0");
  EXPECT_EQ((InputProblem{"p.json", "", "not valid JSON"}).text(), "p.json: not valid JSON");
  EXPECT_EQ((InputProblem{"", "", "no robot given"}).text(), "no robot given");
}

TEST(InputProblemTest, AnInputErrorHoldsEveryProblemInOrder) {
  const std::vector<InputProblem> problems{{"a.json", "x", "first"}, {"", "y", "second"}};
  const InputError e(problems);
  EXPECT_EQ(std::string(e.what()), "a.json: x: first\ny: second");
  EXPECT_EQ(e.details(), problems);
  EXPECT_THAT(e.problems(), ElementsAre("a.json: x: first", "y: second"));
  // Sentences only: neither file nor field.
  const InputError sentences(std::vector<std::string>{"one", "two"});
  EXPECT_THAT(sentences.details(), ElementsAre(InputProblem{"", "", "one"}, InputProblem{"", "", "two"}));
  EXPECT_EQ(std::string(sentences.what()), "one\ntwo");
  EXPECT_THAT(InputError("alone").details(), ElementsAre(InputProblem{"", "", "alone"}));
}

// ---- JsonReader --------------------------------------------------------------------------------

// The problems found reading one double field `key` of `json` with `rule`; `value` is updated
// only when the field is good.
std::vector<InputProblem> readDouble(const Json& json, const char* key, double& value, const Rule& rule,
                                     Need need = Need::Required) {
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "", problems);
  reader.field(key, value, need, rule);
  reader.finish();
  return problems;
}

std::vector<InputProblem> readInt(const Json& json, int& value, const Rule& rule = Rule{}) {
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "", problems);
  reader.field("n", value, Need::Required, rule);
  reader.finish();
  return problems;
}

TEST(JsonReaderTest, AMissingRequiredFieldIsNamedWithItsFile) {
  const Json json = Json::object();
  double mass = 7.0;
  EXPECT_THAT(readDouble(json, "mass", mass, io::positive("kg")),
              ElementsAre(InputProblem{kFile, "mass", "missing required field"}));
  EXPECT_EQ(mass, 7.0);
  // An optional one may be left out: nothing said, the value kept.
  EXPECT_THAT(readDouble(json, "mass", mass, io::positive("kg"), Need::Optional), IsEmpty());
  EXPECT_EQ(mass, 7.0);
}

TEST(JsonReaderTest, AGoodValueIsRead) {
  const Json json = Json::parse(R"({"mass": 1.25, "n": 3, "ok": true, "name": "hexa", "list": [1, 2.5]})");
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "", problems);
  double mass = 0;
  int n = 0;
  bool ok = false;
  std::string name;
  std::vector<double> list{9};
  reader.field("mass", mass, Need::Required, io::positive("kg"));
  reader.field("n", n, Need::Required, io::atLeast(1, ""));
  reader.field("ok", ok, Need::Required);
  reader.field("name", name, Need::Required);
  reader.field("list", list, Need::Required, Rule{});
  reader.finish();
  EXPECT_THAT(problems, IsEmpty());
  EXPECT_EQ(mass, 1.25);
  EXPECT_EQ(n, 3);
  EXPECT_TRUE(ok);
  EXPECT_EQ(name, "hexa");
  EXPECT_EQ(list, (std::vector<double>{1, 2.5}));
}

// Keys no field asked for are reported by finish(), with the keys that are allowed in that
// object: the ones asked for (found or not, and through has()), in alphabetical order.
TEST(JsonReaderTest, AnUnknownKeyIsReportedWithTheAllowedKeys) {
  const Json json = Json::parse(R"({"size": 2, "mass": 1, "colour": "red"})");
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "", problems);
  double size = 0, mass = 0, length = 0;
  reader.field("size", size, Need::Required, Rule{});
  reader.field("mass", mass, Need::Required, Rule{});
  reader.field("length", length, Need::Optional, Rule{});
  EXPECT_FALSE(reader.has("legs"));
  EXPECT_TRUE(problems.empty());  // unknown keys wait for finish()
  reader.finish();
  EXPECT_THAT(problems, ElementsAre(InputProblem{kFile, "colour",
                                                 "unknown field (allowed here: legs, length, mass, size)"}));
  EXPECT_EQ(size, 2.0);
  EXPECT_EQ(mass, 1.0);
}

TEST(JsonReaderTest, HasMarksAKeyAsKnown) {
  const Json json = Json::parse(R"({"extra": 1})");
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "", problems);
  EXPECT_TRUE(reader.has("extra"));
  EXPECT_FALSE(reader.has("other"));
  reader.finish();
  EXPECT_THAT(problems, IsEmpty());
}

TEST(JsonReaderTest, WrongTypesAreNamed) {
  const Json json = Json::parse(
      R"({"d1": "1", "d2": true, "d3": null, "d4": [1], "d5": {}, "b": 1, "s": 3, "v": 3, "a": "x",
          "e": 3, "f": "fast", "i": "2"})");
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "", problems);
  double d = 0.5;
  for (const char* key : {"d1", "d2", "d3", "d4", "d5"}) reader.field(key, d, Need::Required, Rule{});
  bool b = false;
  reader.field("b", b, Need::Required);
  std::string s = "kept";
  reader.field("s", s, Need::Required);
  std::vector<double> v{1};
  reader.field("v", v, Need::Required, Rule{});
  std::array<double, 3> a{1, 2, 3};
  reader.field("a", a, Need::Required, Rule{});
  Gait gait = Gait::Walk;
  reader.choice("e", gait, Need::Required, {{"trot", Gait::Trot}, {"walk", Gait::Walk}});
  reader.choice("f", gait, Need::Required, {{"trot", Gait::Trot}, {"walk", Gait::Walk}});
  int i = 4;
  reader.field("i", i, Need::Required, Rule{});
  reader.finish();
  EXPECT_THAT(problems, ElementsAre(InputProblem{kFile, "d1", "must be a number, got a string"},
                                    InputProblem{kFile, "d2", "must be a number, got a boolean"},
                                    InputProblem{kFile, "d3", "must be a number, got null"},
                                    InputProblem{kFile, "d4", "must be a number, got a list"},
                                    InputProblem{kFile, "d5", "must be a number, got an object"},
                                    InputProblem{kFile, "b", "must be true or false, got a number"},
                                    InputProblem{kFile, "s", "must be a string, got a number"},
                                    InputProblem{kFile, "v", "must be a list of numbers, got a number"},
                                    InputProblem{kFile, "a", "must be a list of 3 numbers"},
                                    InputProblem{kFile, "e", "must be one of trot, walk; got 3"},
                                    InputProblem{kFile, "f", "must be one of trot, walk; got \"fast\""},
                                    InputProblem{kFile, "i", "must be a number, got a string"}));
  // Nothing was changed.
  EXPECT_EQ(d, 0.5);
  EXPECT_FALSE(b);
  EXPECT_EQ(s, "kept");
  EXPECT_EQ(v, std::vector<double>{1});
  EXPECT_EQ(a, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(gait, Gait::Walk);
  EXPECT_EQ(i, 4);
}

TEST(JsonReaderTest, AChoiceIsReadByItsName) {
  const Json json = Json::parse(R"({"gait": "trot"})");
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "", problems);
  Gait gait = Gait::Walk;
  reader.choice("gait", gait, Need::Required, {{"trot", Gait::Trot}, {"walk", Gait::Walk}});
  reader.finish();
  EXPECT_THAT(problems, IsEmpty());
  EXPECT_EQ(gait, Gait::Trot);
}

// JSON text cannot hold them, but a Json built in code can (and a reader may be given one).
TEST(JsonReaderTest, NonFiniteNumbersAreRefused) {
  const Json json{{"a", std::nan("")}, {"b", kInf}, {"c", -kInf}};
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "", problems);
  double a = 1, b = 2, c = 3;
  reader.field("a", a, Need::Required, Rule{});
  reader.field("b", b, Need::Required, io::positive("m"));
  reader.field("c", c, Need::Required, Rule{});
  reader.finish();
  EXPECT_THAT(problems, ElementsAre(InputProblem{kFile, "a", "must be a finite number, got nan"},
                                    InputProblem{kFile, "b", "must be a finite number, got inf"},
                                    InputProblem{kFile, "c", "must be a finite number, got -inf"}));
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 2);
  EXPECT_EQ(c, 3);
}

TEST(JsonReaderTest, OutOfRangeValuesAreRefusedWithTheRule) {
  double v = 0.5;
  EXPECT_THAT(readDouble(Json{{"x", -0.12}}, "x", v, io::positive("m")),
              ElementsAre(InputProblem{kFile, "x", "must be > 0 m, got -0.12"}));
  EXPECT_THAT(readDouble(Json{{"x", 1.5}}, "x", v, io::within(0, 1, "")),
              ElementsAre(InputProblem{kFile, "x", "must be within [0, 1], got 1.5"}));
  EXPECT_THAT(readDouble(Json{{"x", 0.5}}, "x", v, io::atLeast(1, "kg")),
              ElementsAre(InputProblem{kFile, "x", "must be >= 1 kg, got 0.5"}));
  EXPECT_THAT(readDouble(Json{{"x", 7}}, "x", v, Rule{-kInf, 5, false, true, "rad"}),
              ElementsAre(InputProblem{kFile, "x", "must be < 5 rad, got 7"}));
  EXPECT_EQ(v, 0.5);  // every one refused
}

// Closed bounds admit the bound itself, open ones do not (not even -0 for "> 0").
TEST(JsonReaderTest, BoundsThemselvesFollowTheirBrackets) {
  double v = 0.5;
  EXPECT_THAT(readDouble(Json{{"x", 0}}, "x", v, io::within(0, 1, "")), IsEmpty());
  EXPECT_EQ(v, 0.0);
  EXPECT_THAT(readDouble(Json{{"x", 1}}, "x", v, io::within(0, 1, "")), IsEmpty());
  EXPECT_EQ(v, 1.0);
  EXPECT_THAT(readDouble(Json{{"x", 1}}, "x", v, io::atLeast(1, "")), IsEmpty());
  EXPECT_THAT(readDouble(Json{{"x", 5}}, "x", v, Rule{-kInf, 5, false, false, ""}), IsEmpty());
  EXPECT_EQ(v, 5.0);

  v = 0.5;
  EXPECT_THAT(readDouble(Json{{"x", 0}}, "x", v, io::positive("m")),
              ElementsAre(InputProblem{kFile, "x", "must be > 0 m, got 0"}));
  EXPECT_THAT(readDouble(Json{{"x", -0.0}}, "x", v, io::positive("m")),
              ElementsAre(InputProblem{kFile, "x", "must be > 0 m, got -0"}));
  EXPECT_THAT(readDouble(Json{{"x", 1}}, "x", v, Rule{0, 1, false, true, "s"}),
              ElementsAre(InputProblem{kFile, "x", "must be within [0, 1) s, got 1"}));
  EXPECT_THAT(readDouble(Json{{"x", 0}}, "x", v, Rule{0, 1, true, false, "s"}),
              ElementsAre(InputProblem{kFile, "x", "must be within (0, 1] s, got 0"}));
  EXPECT_THAT(readDouble(Json{{"x", 5}}, "x", v, Rule{-kInf, 5, false, true, ""}),
              ElementsAre(InputProblem{kFile, "x", "must be < 5, got 5"}));
  EXPECT_EQ(v, 0.5);
  // Just inside an open bound is allowed.
  EXPECT_THAT(readDouble(Json{{"x", 4.9e-324}}, "x", v, io::positive("m")), IsEmpty());
  EXPECT_EQ(v, 4.9e-324);
}

// Whole numbers over the whole int range: 2^31 - 1 = 2147483647 and -2^31 = -2147483648 are
// ints, one beyond either is not.
TEST(JsonReaderTest, IntFieldsTakeWholeNumbersOfTheIntRange) {
  int n = 4;
  EXPECT_THAT(readInt(Json::parse(R"({"n": 2.5})"), n),
              ElementsAre(InputProblem{kFile, "n", "must be a whole number, got 2.5"}));
  EXPECT_EQ(n, 4);
  EXPECT_THAT(readInt(Json::parse(R"({"n": 2147483647})"), n), IsEmpty());
  EXPECT_EQ(n, 2147483647);
  EXPECT_THAT(readInt(Json::parse(R"({"n": -2147483648})"), n), IsEmpty());
  EXPECT_EQ(n, -2147483647 - 1);
  n = 4;
  const std::string range = "must be a whole number within [-2147483648, 2147483647], got ";
  EXPECT_THAT(readInt(Json::parse(R"({"n": 2147483648})"), n),
              ElementsAre(InputProblem{kFile, "n", range + "2147483648"}));
  EXPECT_THAT(readInt(Json::parse(R"({"n": -2147483649})"), n),
              ElementsAre(InputProblem{kFile, "n", range + "-2147483649"}));
  EXPECT_EQ(n, 4);
  // A whole number written with a fraction is one all the same.
  EXPECT_THAT(readInt(Json::parse(R"({"n": 3.0})"), n), IsEmpty());
  EXPECT_EQ(n, 3);
  // The field's rule comes first.
  EXPECT_THAT(readInt(Json::parse(R"({"n": 0})"), n, io::within(1, 10, "")),
              ElementsAre(InputProblem{kFile, "n", "must be within [1, 10], got 0"}));
  EXPECT_EQ(n, 3);
}

TEST(JsonReaderTest, AFixedLengthListMustHaveItsLength) {
  std::array<double, 3> size{0.1, 0.2, 0.3};
  auto read = [&](const Json& json) {
    std::vector<InputProblem> problems;
    JsonReader reader(json, kFile, "", problems);
    reader.field("size", size, Need::Required, io::positive("m"));
    reader.finish();
    return problems;
  };
  EXPECT_THAT(read(Json::parse(R"({"size": [1, 2]})")),
              ElementsAre(InputProblem{kFile, "size", "must be a list of 3 numbers, got 2"}));
  EXPECT_THAT(read(Json::parse(R"({"size": [1, 2, 3, 4]})")),
              ElementsAre(InputProblem{kFile, "size", "must be a list of 3 numbers, got 4"}));
  EXPECT_THAT(read(Json::parse(R"({"size": []})")),
              ElementsAre(InputProblem{kFile, "size", "must be a list of 3 numbers, got 0"}));
  EXPECT_EQ(size, (std::array<double, 3>{0.1, 0.2, 0.3}));
  EXPECT_THAT(read(Json::parse(R"({"size": [1, 2, 3]})")), IsEmpty());
  EXPECT_EQ(size, (std::array<double, 3>{1, 2, 3}));
}

// One bad element rejects the whole list: the old value stays, element by element, and each
// bad element is named by its index.
TEST(JsonReaderTest, ARejectedListLeavesTheOldValueUntouched) {
  std::array<double, 3> size{0.1, 0.2, 0.3};
  std::vector<double> knots{1, 2};
  const Json json = Json::parse(R"({"size": [-1, 0.5, "x"], "knots": [3, 4, 0, 6]})");
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "", problems);
  reader.field("size", size, Need::Required, io::positive("m"));
  reader.field("knots", knots, Need::Required, io::positive("s"));
  reader.finish();
  EXPECT_THAT(problems, ElementsAre(InputProblem{kFile, "size[0]", "must be > 0 m, got -1"},
                                    InputProblem{kFile, "size[2]", "must be a number, got a string"},
                                    InputProblem{kFile, "knots[2]", "must be > 0 s, got 0"}));
  EXPECT_EQ(size, (std::array<double, 3>{0.1, 0.2, 0.3}));
  EXPECT_EQ(knots, (std::vector<double>{1, 2}));
}

TEST(JsonReaderTest, AListOfNumbersTakesAnyLength) {
  std::vector<double> knots{1, 2};
  const Json json = Json::parse(R"({"a": [], "b": [0.5, 1.5, 2.5]})");
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "", problems);
  reader.field("a", knots, Need::Required, io::positive("s"));
  EXPECT_THAT(knots, IsEmpty());
  reader.field("b", knots, Need::Required, io::positive("s"));
  EXPECT_EQ(knots, (std::vector<double>{0.5, 1.5, 2.5}));
  reader.finish();
  EXPECT_THAT(problems, IsEmpty());
}

// ---- nested objects ----------------------------------------------------------------------------

struct Segment {
  std::array<double, 3> size{0.1, 0.1, 0.1};
  double mass = 1.0;
};
struct Legs {
  Segment thigh;
  int count = 4;
};
struct Robot {
  std::string name = "r";
  Legs legs;
};

template <class Archive>
void visit(Archive& ar, Segment& s) {
  ar.field("size", s.size, Need::Required, io::positive("m"));
  ar.field("mass", s.mass, Need::Optional, io::positive("kg"));
}
template <class Archive>
void visit(Archive& ar, Legs& l) {
  ar.object("thigh", l.thigh, Need::Required);
  ar.field("count", l.count, Need::Required, io::within(1, 8, ""));
}
template <class Archive>
void visit(Archive& ar, Robot& r) {
  ar.field("name", r.name, Need::Required);
  ar.object("legs", r.legs, Need::Required);
}

std::vector<InputProblem> readRobot(const std::string& text, Robot& robot) {
  const Json json = Json::parse(text);
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "", problems);
  visit(reader, robot);
  reader.finish();
  return problems;
}

TEST(JsonReaderTest, NestedObjectsNameTheirFieldsByPath) {
  Robot robot;
  EXPECT_THAT(
      readRobot(R"({"name": "x", "legs": {"count": 4, "thigh": {"size": [0.1, -0.12, 0.3]}}})", robot),
      ElementsAre(InputProblem{kFile, "legs.thigh.size[1]", "must be > 0 m, got -0.12"}));
  EXPECT_THAT(
      readRobot(R"({"name": "x", "legs": {"count": 4, "thigh": {"size": [1, 1, 1], "mas": 2}}})", robot),
      ElementsAre(InputProblem{kFile, "legs.thigh.mas", "unknown field (allowed here: mass, size)"}));
  EXPECT_THAT(readRobot(R"({"name": "x", "legs": {"count": 4}})", robot),
              ElementsAre(InputProblem{kFile, "legs.thigh", "missing required field"}));
  // The path of a reader given one, and problems reported at its keys.
  const Json json = Json::parse(R"({"b": [1, -2]})");
  std::vector<InputProblem> problems;
  JsonReader reader(json, kFile, "a", problems);
  EXPECT_EQ(reader.pathOf("b"), "a.b");
  EXPECT_EQ(reader.file(), kFile);
  std::array<double, 2> b{1, 1};
  reader.field("b", b, Need::Required, io::positive(""));
  reader.problem("c", "must be <= a.b");
  reader.finish();
  EXPECT_THAT(problems, ElementsAre(InputProblem{kFile, "a.b[1]", "must be > 0, got -2"},
                                    InputProblem{kFile, "a.c", "must be <= a.b"}));
}

// Something that is not an object is reported once, at its path, and read as empty: its
// required fields are not reported missing on top of it.
TEST(JsonReaderTest, NotAnObjectIsReportedOnce) {
  Robot robot;
  EXPECT_THAT(readRobot(R"({"name": "x", "legs": [1, 2]})", robot),
              ElementsAre(InputProblem{kFile, "legs", "must be an object, got a list"}));
  EXPECT_THAT(readRobot(R"({"name": "x", "legs": {"count": 4, "thigh": 3}})", robot),
              ElementsAre(InputProblem{kFile, "legs.thigh", "must be an object, got a number"}));
  Robot untouched;
  EXPECT_THAT(readRobot(R"([1, 2])", untouched),
              ElementsAre(InputProblem{kFile, "(top level)", "must be an object, got a list"}));
  EXPECT_THAT(readRobot(R"("robot")", untouched),
              ElementsAre(InputProblem{kFile, "(top level)", "must be an object, got a string"}));
  EXPECT_EQ(untouched.name, "r");
}

// Every problem is reported, in the order of the field list (unknown keys at the end of their
// object), not just the first; the good fields are read all the same.
TEST(JsonReaderTest, EveryProblemIsReported) {
  Robot robot;
  const auto problems = readRobot(
      R"({"name": 5, "legs": {"count": 9, "thigh": {"size": [0, 1, -1], "mass": 2.5, "x": 1}, "y": 2}, "z": 3})",
      robot);
  EXPECT_THAT(problems,
              ElementsAre(InputProblem{kFile, "name", "must be a string, got a number"},
                          InputProblem{kFile, "legs.thigh.size[0]", "must be > 0 m, got 0"},
                          InputProblem{kFile, "legs.thigh.size[2]", "must be > 0 m, got -1"},
                          InputProblem{kFile, "legs.thigh.x", "unknown field (allowed here: mass, size)"},
                          InputProblem{kFile, "legs.count", "must be within [1, 8], got 9"},
                          InputProblem{kFile, "legs.y", "unknown field (allowed here: count, thigh)"},
                          InputProblem{kFile, "z", "unknown field (allowed here: legs, name)"}));
  EXPECT_EQ(robot.legs.thigh.mass, 2.5);
  EXPECT_EQ(robot.legs.thigh.size, (std::array<double, 3>{0.1, 0.1, 0.1}));
  EXPECT_EQ(robot.legs.count, 4);
  // As an InputError: one line per problem, "file: field: message".
  const InputError error(problems);
  EXPECT_EQ(error.problems().size(), 7u);
  EXPECT_EQ(error.problems()[1], "robots/x.json: legs.thigh.size[0]: must be > 0 m, got 0");
  EXPECT_THAT(std::string(error.what()),
              HasSubstr("robots/x.json: name: must be a string, got a number\n"
                        "robots/x.json: legs.thigh.size[0]: must be > 0 m, got 0\n"));
}

// A reader without a file (a command line's --set, say) leaves the file empty.
TEST(JsonReaderTest, AReaderWithoutAFileLeavesItEmpty) {
  const Json json = Json::parse(R"({"x": -1})");
  std::vector<InputProblem> problems;
  JsonReader reader(json, "", "walk", problems);
  double x = 1;
  reader.field("x", x, Need::Required, io::positive("s"));
  reader.finish();
  ASSERT_THAT(problems, ElementsAre(InputProblem{"", "walk.x", "must be > 0 s, got -1"}));
  EXPECT_EQ(problems[0].text(), "walk.x: must be > 0 s, got -1");
}

// ---- JsonWriter and dumpJson -------------------------------------------------------------------

TEST(DumpJsonTest, ObjectsIndentedByTwoAndListsOfPlainValuesOnOneLine) {
  Json json;
  json["name"] = "x";
  json["size"] = {0.1, 0.2, 0.3};
  json["legs"] = {{"count", 4}, {"ok", true}};
  json["empty"] = Json::object();
  json["none"] = Json::array();
  json["rows"] = Json::array({Json::array({1, 2}), Json::array({3})});
  json["items"] = Json::array({Json{{"a", 1}}});
  json["mixed"] = Json::array({1, "two", nullptr, false});
  EXPECT_EQ(io::dumpJson(json),
            "{\n"
            "  \"name\": \"x\",\n"
            "  \"size\": [0.1, 0.2, 0.3],\n"
            "  \"legs\": {\n"
            "    \"count\": 4,\n"
            "    \"ok\": true\n"
            "  },\n"
            "  \"empty\": {},\n"
            "  \"none\": [],\n"
            "  \"rows\": [\n"
            "    [1, 2],\n"
            "    [3]\n"
            "  ],\n"
            "  \"items\": [\n"
            "    {\n"
            "      \"a\": 1\n"
            "    }\n"
            "  ],\n"
            "  \"mixed\": [1, \"two\", null, false]\n"
            "}\n");
  EXPECT_EQ(io::dumpJson(Json(3)), "3\n");
  EXPECT_EQ(io::dumpJson(Json{1.5, 2}), "[1.5, 2]\n");
}

struct Everything {
  double time = 1.0 / 3.0;
  int seed = 2147483647;
  bool fixed = true;
  std::string label = "tab\there \"quoted\"";
  std::vector<double> knots{0.1, 1e-7, -2.5};
  std::array<double, 2> range{-1.0, 6.02214076e23};
  Gait gait = Gait::Walk;
  Segment part;
};

template <class Archive>
void visit(Archive& ar, Everything& e) {
  ar.field("time", e.time, Need::Required, io::positive("s"));
  ar.field("seed", e.seed, Need::Required, Rule{});
  ar.field("fixed", e.fixed, Need::Required);
  ar.field("label", e.label, Need::Required);
  ar.field("knots", e.knots, Need::Required, Rule{});
  ar.field("range", e.range, Need::Required, Rule{});
  ar.choice("gait", e.gait, Need::Required, {{"trot", Gait::Trot}, {"walk", Gait::Walk}});
  ar.object("part", e.part, Need::Required);
}

// Written through the field list and read back through it: the same values, bit for bit.
TEST(JsonWriterTest, WhatIsWrittenReadsBackTheSame) {
  Everything written;
  written.part.size = {0.3, 0.2, 0.1};
  written.part.mass = 0.7;
  const std::string text = io::toJsonText("leggen.test/1", written);
  EXPECT_EQ(text,
            "{\n"
            "  \"schema\": \"leggen.test/1\",\n"
            "  \"time\": 0.3333333333333333,\n"
            "  \"seed\": 2147483647,\n"
            "  \"fixed\": true,\n"
            "  \"label\": \"tab\\there \\\"quoted\\\"\",\n"
            "  \"knots\": [0.1, 1e-07, -2.5],\n"
            "  \"range\": [-1.0, 6.02214076e+23],\n"
            "  \"gait\": \"walk\",\n"
            "  \"part\": {\n"
            "    \"size\": [0.3, 0.2, 0.1],\n"
            "    \"mass\": 0.7\n"
            "  }\n"
            "}\n");

  Json json = io::parseJson(text, "test.json");
  json.erase("schema");
  Everything read;
  read.time = 0;
  read.seed = 0;
  read.fixed = false;
  read.label.clear();
  read.knots.clear();
  read.range = {0, 0};
  read.gait = Gait::Trot;
  std::vector<InputProblem> problems;
  JsonReader reader(json, "test.json", "", problems);
  visit(reader, read);
  reader.finish();
  EXPECT_THAT(problems, IsEmpty());
  EXPECT_EQ(read.time, 1.0 / 3.0);
  EXPECT_EQ(read.seed, 2147483647);
  EXPECT_TRUE(read.fixed);
  EXPECT_EQ(read.label, written.label);
  EXPECT_EQ(read.knots, written.knots);
  EXPECT_EQ(read.range, written.range);
  EXPECT_EQ(read.gait, Gait::Walk);
  EXPECT_EQ(read.part.size, written.part.size);
  EXPECT_EQ(read.part.mass, 0.7);
}

// ---- parseJson and readJsonFile ----------------------------------------------------------------

TEST(ParseJsonTest, ErrorsNameTheFileAndThePlaceWithoutTheLibrarysPrefix) {
  // `{"a": 1,}`: the `}` in column 9 where a key should be.
  const std::string one = testing::inputErrorOf([] { io::parseJson(R"({"a": 1,})", "robots/x.json"); });
  EXPECT_EQ(one.rfind("robots/x.json: not valid JSON: parse error at line 1, column 9: ", 0), 0u) << one;
  EXPECT_THAT(one, Not(HasSubstr("[json.exception")));
  // The same over three lines: the `}` opens line 3.
  const std::string three = testing::inputErrorOf([] { io::parseJson("{\n  \"a\": 1,\n}", "p.json"); });
  EXPECT_EQ(three.rfind("p.json: not valid JSON: parse error at line 3, column 1: ", 0), 0u) << three;
  EXPECT_THAT(three, Not(HasSubstr("[json.exception")));
  // A number beyond a double is not JSON we can read either.
  const std::string huge =
      testing::inputErrorOf([] { io::parseJson(R"({"walk": {"time": 1e999}})", "p.json"); });
  EXPECT_EQ(huge, "p.json: not valid JSON: number overflow parsing '1e999'");
  const std::string empty = testing::inputErrorOf([] { io::parseJson("", "empty.json"); });
  EXPECT_EQ(empty.rfind("empty.json: not valid JSON: parse error at line 1, column 1: ", 0), 0u) << empty;
  // Good text parses, keys in their order.
  const Json j = io::parseJson(R"({"b": 1, "a": [true]})", "ok.json");
  EXPECT_EQ(j.dump(), R"({"b":1,"a":[true]})");
}

// A key given twice in one object would lose its first value silently: refused, naming its path
// of object keys. Equal keys in different objects (side by side, nested, in a list) are fine.
TEST(ParseJsonTest, AKeyGivenTwiceInOneObjectIsRefusedAtItsPath) {
  EXPECT_EQ(testing::inputErrorOf([] { io::parseJson(R"({"a": 1, "b": 2, "a": 3})", "x.json"); }),
            "x.json: a: appears twice in its object (a key may be given once)");
  EXPECT_EQ(testing::inputErrorOf(
                [] { io::parseJson(R"({"genes": {"s0.FL.hip": 1, "s0.FL.hip": 2}, "z": 0})", "g.json"); }),
            "g.json: genes.s0.FL.hip: appears twice in its object (a key may be given once)");
  EXPECT_EQ(
      testing::inputErrorOf([] { io::parseJson(R"({"l": [{"a": {"b": 1, "c": 2, "b": 0}}]})", "n.json"); }),
      "n.json: l.a.b: appears twice in its object (a key may be given once)");
  const Json j = io::parseJson(R"({"a": {"a": 1}, "b": {"a": 2}, "l": [{"a": 1}, {"a": 2}]})", "ok.json");
  EXPECT_EQ(j["l"][1]["a"], 2);
}

// A text nested deeper than any file of ours is refused, not walked into a stack overflow (the
// fuzzers' find: 200 000 brackets); 64 levels still parse.
TEST(ParseJsonTest, TextNestedBeyond64LevelsIsRefused) {
  const std::string deep = "{\"a\": " + std::string(200000, '[') + std::string(200000, ']') + "}";
  EXPECT_EQ(testing::inputErrorOf([&] { io::parseJson(deep, "deep.json"); }),
            "deep.json: nested more than 64 levels deep (no file of ours is)");
  const std::string ok = std::string(63, '[') + std::string(63, ']');
  EXPECT_EQ(io::parseJson(ok, "ok.json").dump(), ok);
  const std::string over = std::string(66, '[') + std::string(66, ']');
  EXPECT_THROW(io::parseJson(over, "over.json"), InputError);
}

TEST(ReadJsonFileTest, AFolderAMissingFileAndABrokenFileAreNamed) {
  const std::string dir = testing::freshDir("json_archive_files", testing::FreshDir::Empty);
  std::filesystem::create_directories(dir + "/folder.json");
  EXPECT_EQ(testing::inputErrorOf([&] { io::readJsonFile(dir + "/folder.json"); }),
            dir + "/folder.json: a folder, not a file");
  EXPECT_EQ(testing::inputErrorOf([&] { io::readJsonFile(dir + "/missing.json"); }),
            dir + "/missing.json: cannot open the file for reading");
  // tests/data/not_json.json: a list cut by a `}` at the start of line 4.
  const std::string broken = testing::repoPath("tests/data/not_json.json");
  const std::string message = testing::inputErrorOf([&] { io::readJsonFile(broken); });
  EXPECT_EQ(message.rfind(broken + ": not valid JSON: parse error at line 4, column 1: ", 0), 0u) << message;
  std::ofstream(dir + "/good.json") << R"({"x": [1, 2.5]})";
  EXPECT_EQ(io::readJsonFile(dir + "/good.json"), Json::parse(R"({"x": [1, 2.5]})"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace leggen
