// Reading and writing config structs through one field list per struct.
//
// Each struct has a `template <class Archive> void visit(Archive&, T&)` that names its fields once;
// JsonReader uses it to load and check a file, JsonWriter to save one (one field list per
// struct). The reader is strict: unknown keys, missing required keys, wrong types, non-finite
// numbers and out-of-range values are all reported, every one of them, each with the file and the
// field path ("legs.thigh.size[1]").
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "leggen/common/error.h"

namespace leggen::io {

using Json = nlohmann::ordered_json;

/// Allowed range of a number, with its unit for messages.
struct Rule {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false;  ///< lo itself is not allowed
  bool hiOpen = false;
  const char* unit = "";
};
/// Shorthands for the common rules.
inline Rule positive(const char* unit) { return Rule{0.0, Rule{}.hi, true, false, unit}; }
inline Rule atLeast(double lo, const char* unit) { return Rule{lo, Rule{}.hi, false, false, unit}; }
inline Rule within(double lo, double hi, const char* unit) { return Rule{lo, hi, false, false, unit}; }

enum class Need { Required, Optional };

/// Formats a number for messages with the fewest digits that read back the same: plain decimals
/// for magnitudes from 0.0001 up to 1e7 (0.0005, 100000), the shorter form beyond (1e-07, 1e+12).
std::string formatNumber(double value);

/// Describes `rule` as "> 0 m", "within [0, 1]" and so on.
std::string describeRule(const Rule& rule);

class JsonReader {
 public:
  /// Reads fields of `object` found at `path` (empty for the root) in `file`; problems are added
  /// to `problems`. An object that is not a JSON object is reported once and read as empty.
  JsonReader(const Json& object, std::string file, std::string path, std::vector<InputProblem>& problems);

  // `help` (one sentence on what the field means) is for the parameter catalog; readers and
  // writers pass it by.
  void field(const char* key, double& value, Need need, const Rule& rule, const char* help = nullptr);
  void field(const char* key, int& value, Need need, const Rule& rule, const char* help = nullptr);
  void field(const char* key, bool& value, Need need, const char* help = nullptr);
  void field(const char* key, std::string& value, Need need);
  void field(const char* key, std::vector<double>& value, Need need, const Rule& rule);
  template <std::size_t N>
  void field(const char* key, std::array<double, N>& value, Need need, const Rule& rule);

  /// A string chosen from `options` (name, value) pairs.
  template <class E>
  void choice(const char* key, E& value, Need need, std::initializer_list<std::pair<const char*, E>> options,
              const char* help = nullptr);

  /// A nested object read with visit(reader, value).
  template <class T>
  void object(const char* key, T& value, Need need);

  /// A list of objects, each read with visit(reader, item) (paths "key[0].field").
  template <class T>
  void list(const char* key, std::vector<T>& values, Need need);

  /// Whether `key` is present (marks it as known).
  bool has(const char* key);

  /// Reports a problem at `key` of this object (for checks across fields).
  void problem(const std::string& key, const std::string& what);
  /// Reports keys that no field() call asked for. Call once, after all fields.
  void finish();

  std::string pathOf(const std::string& key) const;
  const std::string& file() const { return m_file; }

 private:
  const Json* find(const char* key, Need need);
  bool readNumber(const Json& j, const std::string& path, double& out, const Rule& rule);

  const Json& m_object;
  std::string m_file;
  std::string m_path;
  std::vector<InputProblem>& m_problems;
  std::set<std::string> m_known;
  bool m_isObject;
};

class JsonWriter {
 public:
  explicit JsonWriter(Json& out) : m_out(out) { m_out = Json::object(); }

  template <class T>
  void field(const char* key, const T& value, Need = Need::Required, const Rule& = {},
             const char* = nullptr) {
    m_out[key] = value;
  }
  void field(const char* key, const std::string& value, Need = Need::Required) { m_out[key] = value; }
  void field(const char* key, const bool& value, Need = Need::Required, const char* = nullptr) {
    m_out[key] = value;
  }
  template <class E>
  void choice(const char* key, const E& value, Need, std::initializer_list<std::pair<const char*, E>> options,
              const char* = nullptr) {
    for (const auto& [name, option] : options)
      if (option == value) m_out[key] = name;
  }
  template <class T>
  void object(const char* key, T& value, Need) {
    Json child;
    JsonWriter writer(child);
    visit(writer, value);
    m_out[key] = std::move(child);
  }
  template <class T>
  void list(const char* key, std::vector<T>& values, Need) {
    Json items = Json::array();
    for (T& value : values) {
      Json child;
      JsonWriter writer(child);
      visit(writer, value);
      items.push_back(std::move(child));
    }
    m_out[key] = std::move(items);
  }
  bool has(const char*) { return true; }
  void problem(const std::string&, const std::string&) {}
  void finish() {}

 private:
  Json& m_out;
};

/// JSON text for people: objects indented by 2, lists of plain values kept on one line.
std::string dumpJson(const Json& json);

/// `value` written through its visit() field list, under a first key "schema": `schema`, as
/// dumpJson text (robot and parameter files).
template <class T>
std::string toJsonText(const char* schema, T value) {
  Json fields;
  JsonWriter writer(fields);
  visit(writer, value);
  Json out;
  out["schema"] = schema;
  out.update(fields);
  return dumpJson(out);
}

/// Reads and parses a JSON file. Throws InputError naming the file when it cannot be read or
/// is not JSON (with line and column).
Json readJsonFile(const std::string& file);
/// Parses JSON text that came from `file` (used for messages). Throws InputError.
Json parseJson(const std::string& text, const std::string& file);
/// What went wrong reading a JSON value, for people: the JSON library's messages without their
/// "[json.exception.…]" prefix, and "key 'x' not found" as "no key 'x'"; other messages as they are.
std::string describeJsonError(const std::exception& error);

// ---- template members --------------------------------------------------------------------------

template <std::size_t N>
void JsonReader::field(const char* key, std::array<double, N>& value, Need need, const Rule& rule) {
  const Json* j = find(key, need);
  if (!j) return;
  const std::string path = pathOf(key);
  if (!j->is_array() || j->size() != N) {
    problem(key, "must be a list of " + std::to_string(N) + " numbers" +
                     (j->is_array() ? ", got " + std::to_string(j->size()) : ""));
    return;
  }
  std::array<double, N> read = value;
  bool ok = true;
  for (std::size_t i = 0; i < N; ++i)
    ok &= readNumber((*j)[i], path + "[" + std::to_string(i) + "]", read[i], rule);
  if (ok) value = read;
}

template <class E>
void JsonReader::choice(const char* key, E& value, Need need,
                        std::initializer_list<std::pair<const char*, E>> options, const char*) {
  const Json* j = find(key, need);
  if (!j) return;
  std::string names;
  for (const auto& [name, option] : options) {
    if (j->is_string() && j->get<std::string>() == name) {
      value = option;
      return;
    }
    names += names.empty() ? name : std::string(", ") + name;
  }
  problem(key, "must be one of " + names + "; got " + j->dump());
}

template <class T>
void JsonReader::object(const char* key, T& value, Need need) {
  const Json* j = find(key, need);
  if (!j) return;
  JsonReader child(*j, m_file, pathOf(key), m_problems);
  visit(child, value);
  child.finish();
}

template <class T>
void JsonReader::list(const char* key, std::vector<T>& values, Need need) {
  const Json* j = find(key, need);
  if (!j) return;
  if (!j->is_array()) {
    problem(key, "must be a list of objects");
    return;
  }
  std::vector<T> read(j->size());
  for (std::size_t i = 0; i < j->size(); ++i) {
    JsonReader child((*j)[i], m_file, pathOf(key) + "[" + std::to_string(i) + "]", m_problems);
    visit(child, read[i]);
    child.finish();
  }
  values = std::move(read);
}

// The whole number at `key` of `j` as a T: nlohmann/json's get<T>() would take a fraction, a
// boolean or a negative number for one and leave a double beyond T's range undefined behaviour.
// @throws std::out_of_range naming the key (the readers add the file).
template <typename T>
T wholeNumber(const Json& j, const char* key) {
  const Json& v = j.at(key);
  if (v.is_number_unsigned() && std::in_range<T>(v.get<std::uint64_t>()))
    return static_cast<T>(v.get<std::uint64_t>());
  if (v.is_number_integer() && !v.is_number_unsigned() && std::in_range<T>(v.get<std::int64_t>()))
    return static_cast<T>(v.get<std::int64_t>());
  throw std::out_of_range(std::string(key) + ": must be a whole number within [" +
                          std::to_string(std::numeric_limits<T>::min()) + ", " +
                          std::to_string(std::numeric_limits<T>::max()) + "], got " + v.dump());
}

/// The field rules (`visit`'s ranges and choices) that `value` breaks, as a file holding it would
/// be told: written through its field list and read back with the checks. For a struct made in
/// code as much as for one read from a file.
template <class T>
std::vector<InputProblem> fieldProblems(const T& value, const std::string& source) {
  Json json;
  JsonWriter writer(json);
  T copy = value;
  visit(writer, copy);
  std::vector<InputProblem> problems;
  JsonReader reader(json, source, "", problems);
  visit(reader, copy);
  return problems;
}

// The file's "schema" if it is an object with a string there, else "" (get would throw).
inline std::string schemaOf(const Json& j) {
  return j.is_object() && j.contains("schema") && j.at("schema").is_string()
             ? j.at("schema").get<std::string>()
             : std::string();
}

}  // namespace leggen::io
