#include "io/json_archive.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <sstream>

#include "leggen/common/error.h"

namespace leggen::io {

std::string formatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // Plain decimals where people write them so (0.0005, 100000), the scientific form beyond.
  const double magnitude = std::fabs(value);
  const bool plain = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e7);
  char buffer[400];
  const auto result = plain ? std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed)
                            : std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string describeRule(const Rule& rule) {
  const std::string unit = *rule.unit ? std::string(" ") + rule.unit : "";
  const bool hasLo = std::isfinite(rule.lo), hasHi = std::isfinite(rule.hi);
  if (hasLo && hasHi)
    return std::string("within ") + (rule.loOpen ? "(" : "[") + formatNumber(rule.lo) + ", " +
           formatNumber(rule.hi) + (rule.hiOpen ? ")" : "]") + unit;
  if (hasLo) return (rule.loOpen ? "> " : ">= ") + formatNumber(rule.lo) + unit;
  if (hasHi) return (rule.hiOpen ? "< " : "<= ") + formatNumber(rule.hi) + unit;
  return "a finite number";
}

namespace {

std::string typeName(const Json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "a list";
  return "an object";
}

bool inRange(double v, const Rule& r) {
  if (r.loOpen ? !(v > r.lo) : !(v >= r.lo)) return false;
  if (r.hiOpen ? !(v < r.hi) : !(v <= r.hi)) return false;
  return true;
}

}  // namespace

JsonReader::JsonReader(const Json& object, std::string file, std::string path,
                       std::vector<InputProblem>& problems)
    : m_object(object),
      m_file(std::move(file)),
      m_path(std::move(path)),
      m_problems(problems),
      m_isObject(object.is_object()) {
  if (!m_isObject)
    m_problems.push_back(
        {m_file, m_path.empty() ? "(top level)" : m_path, "must be an object, got " + typeName(object)});
}

std::string JsonReader::pathOf(const std::string& key) const {
  return m_path.empty() ? key : m_path + "." + key;
}

void JsonReader::problem(const std::string& key, const std::string& what) {
  m_problems.push_back({m_file, pathOf(key), what});
}

const Json* JsonReader::find(const char* key, Need need) {
  m_known.insert(key);
  if (!m_isObject) return nullptr;
  const auto it = m_object.find(key);
  if (it == m_object.end()) {
    if (need == Need::Required) problem(key, "missing required field");
    return nullptr;
  }
  return &*it;
}

bool JsonReader::has(const char* key) {
  m_known.insert(key);
  return m_isObject && m_object.contains(key);
}

bool JsonReader::readNumber(const Json& j, const std::string& path, double& out, const Rule& rule) {
  auto report = [&](const std::string& what) {
    m_problems.push_back({m_file, path, what});
    return false;
  };
  if (!j.is_number()) return report("must be a number, got " + typeName(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) return report("must be a finite number, got " + formatNumber(v));
  if (!inRange(v, rule)) return report("must be " + describeRule(rule) + ", got " + formatNumber(v));
  out = v;
  return true;
}

void JsonReader::field(const char* key, double& value, Need need, const Rule& rule, const char*) {
  if (const Json* j = find(key, need)) readNumber(*j, pathOf(key), value, rule);
}

void JsonReader::field(const char* key, int& value, Need need, const Rule& rule, const char*) {
  const Json* j = find(key, need);
  if (!j) return;
  double v = 0.0;
  if (!readNumber(*j, pathOf(key), v, rule)) return;
  if (v != std::floor(v)) return problem(key, "must be a whole number, got " + formatNumber(v));
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    return problem(key, "must be a whole number within [" + formatNumber(std::numeric_limits<int>::min()) +
                            ", " + formatNumber(std::numeric_limits<int>::max()) + "], got " +
                            formatNumber(v));
  value = static_cast<int>(v);
}

void JsonReader::field(const char* key, bool& value, Need need, const char*) {
  const Json* j = find(key, need);
  if (!j) return;
  if (!j->is_boolean()) return problem(key, "must be true or false, got " + typeName(*j));
  value = j->get<bool>();
}

void JsonReader::field(const char* key, std::string& value, Need need) {
  const Json* j = find(key, need);
  if (!j) return;
  if (!j->is_string()) return problem(key, "must be a string, got " + typeName(*j));
  value = j->get<std::string>();
}

void JsonReader::field(const char* key, std::vector<double>& value, Need need, const Rule& rule) {
  const Json* j = find(key, need);
  if (!j) return;
  if (!j->is_array()) return problem(key, "must be a list of numbers, got " + typeName(*j));
  std::vector<double> read(j->size());
  bool ok = true;
  for (std::size_t i = 0; i < j->size(); ++i)
    ok &= readNumber((*j)[i], pathOf(key) + "[" + std::to_string(i) + "]", read[i], rule);
  if (ok) value = std::move(read);
}

void JsonReader::finish() {
  if (!m_isObject) return;
  std::string allowed;
  for (const std::string& k : m_known) allowed += (allowed.empty() ? "" : ", ") + k;
  for (const auto& item : m_object.items())
    if (!m_known.count(item.key())) problem(item.key(), "unknown field (allowed here: " + allowed + ")");
}

namespace {

void dumpInto(const Json& j, int indent, std::string& out) {
  const std::string pad(2 * indent, ' ');
  const auto plain = [](const Json& x) { return !x.is_object() && !x.is_array(); };
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    bool first = true;
    for (const auto& item : j.items()) {
      out += first ? "" : ",\n";
      first = false;
      out += pad + "  " + Json(item.key()).dump() + ": ";
      dumpInto(item.value(), indent + 1, out);
    }
    out += "\n" + pad + "}";
  } else if (j.is_array() && !j.empty() && !std::all_of(j.begin(), j.end(), plain)) {
    out += "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out += (i ? ",\n" : "") + pad + "  ";
      dumpInto(j[i], indent + 1, out);
    }
    out += "\n" + pad + "]";
  } else if (j.is_array()) {
    out += "[";
    for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump();
    out += "]";
  } else {
    out += j.dump();
  }
}

}  // namespace

std::string dumpJson(const Json& json) {
  std::string out;
  dumpInto(json, 0, out);
  return out + "\n";
}

namespace {

// No file of ours nests deeper than this; the JSON library's writer and copies recurse, so a
// deeper text (a 400 kB one of brackets would do) would overflow the stack instead of being refused.
constexpr int kMaxJsonDepth = 64;
struct TooDeep {};

// The JSON library keeps the last of two equal keys in an object: the first value would be lost
// without a word, so a text that names a key twice is refused. Finds the first such key, as a
// path of object keys ("genes.s0.FL.hip"). Throws TooDeep beyond kMaxJsonDepth.
class DuplicateKeyFinder {
 public:
  bool operator()(int depth, Json::parse_event_t event, const Json& parsed) {
    if (depth > kMaxJsonDepth) throw TooDeep{};
    switch (event) {
      case Json::parse_event_t::object_start: m_objects.emplace_back(); break;
      case Json::parse_event_t::object_end: m_objects.pop_back(); break;
      case Json::parse_event_t::key: {
        Level& level = m_objects.back();
        level.key = parsed.get<std::string>();
        if (!level.seen.insert(level.key).second && m_duplicate.empty()) m_duplicate = path();
        break;
      }
      default: break;
    }
    return true;
  }
  const std::string& duplicate() const { return m_duplicate; }

 private:
  struct Level {
    std::set<std::string> seen;
    std::string key;  // the key being read
  };
  std::string path() const {
    std::string out;
    for (const Level& level : m_objects) out += (out.empty() ? "" : ".") + level.key;
    return out;
  }
  std::vector<Level> m_objects;
  std::string m_duplicate;
};

}  // namespace

std::string describeJsonError(const std::exception& error) {
  std::string what = error.what();
  // nlohmann's "[json.exception.parse_error.101] " prefix means nothing to a user.
  if (const auto close = what.find("] "); what.rfind("[json.exception", 0) == 0 && close != std::string::npos)
    what = what.substr(close + 2);
  // With JSON_DIAGNOSTICS a value below the top comes as "(/reference/walks/0) …": the field
  // path, written as our messages write it (reference.walks[0]).
  std::string where;
  if (const auto close = what.find(") "); what.rfind("(/", 0) == 0 && close != std::string::npos) {
    std::istringstream pointer(what.substr(2, close - 2));
    for (std::string part; std::getline(pointer, part, '/');) {
      const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
      where += index ? "[" + part + "]" : (where.empty() ? "" : ".") + part;
    }
    what = what.substr(close + 2);
  }
  static const std::string keyStart = "key '", keyEnd = "' not found";
  if (what.rfind(keyStart, 0) == 0 && what.size() > keyStart.size() + keyEnd.size() &&
      what.compare(what.size() - keyEnd.size(), keyEnd.size(), keyEnd) == 0)
    what = "no key '" + what.substr(keyStart.size(), what.size() - keyStart.size() - keyEnd.size()) + "'";
  return where.empty() ? what : where + ": " + what;
}

Json parseJson(const std::string& text, const std::string& file) {
  try {
    DuplicateKeyFinder finder;
    Json j = Json::parse(text, std::ref(finder));
    if (!finder.duplicate().empty())
      throw InputError(std::vector<InputProblem>{
          {file, finder.duplicate(), "appears twice in its object (a key may be given once)"}});
    return j;
  } catch (const TooDeep&) {
    throw InputError(std::vector<InputProblem>{
        {file, "",
         "nested more than " + std::to_string(kMaxJsonDepth) + " levels deep (no file of ours is)"}});
  } catch (const Json::exception& e) {
    // Syntax errors, and numbers too large for a double ("number overflow parsing '1e999'").
    throw InputError(std::vector<InputProblem>{{file, "", "not valid JSON: " + describeJsonError(e)}});
  }
}

Json readJsonFile(const std::string& file) {
  std::error_code error;
  auto fail = [&](const char* what) { return InputError(std::vector<InputProblem>{{file, "", what}}); };
  if (std::filesystem::is_directory(file, error)) throw fail("a folder, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw fail("cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw fail("cannot read the file");
  return parseJson(text.str(), file);
}

}  // namespace leggen::io
