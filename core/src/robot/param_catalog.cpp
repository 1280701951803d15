#include "leggen/robot/param_catalog.h"

#include <algorithm>

#include "leggen/common/assert.h"
#include "robot/params_visit.h"

namespace leggen {
namespace {

// An archive that records each field it is shown, with the value it holds (the default).
class CatalogBuilder {
 public:
  CatalogBuilder(std::vector<ParamInfo>& out, std::string section)
      : m_out(out), m_section(std::move(section)) {}

  void field(const char* key, double& value, io::Need, const io::Rule& rule, const char* help = nullptr) {
    add(key, ParamInfo::Kind::Number, value, io::Json(value).dump(), &rule, help);
  }
  void field(const char* key, int& value, io::Need, const io::Rule& rule, const char* help = nullptr) {
    add(key, ParamInfo::Kind::Integer, value, std::to_string(value), &rule, help);
  }
  void field(const char* key, bool& value, io::Need, const char* help = nullptr) {
    add(key, ParamInfo::Kind::Flag, value ? 1.0 : 0.0, value ? "true" : "false", nullptr, help);
  }
  template <class E>
  void choice(const char* key, E& value, io::Need, std::initializer_list<std::pair<const char*, E>> options,
              const char* help = nullptr) {
    ParamInfo& info = add(key, ParamInfo::Kind::Choice, 0.0, "", nullptr, help);
    for (const auto& [name, option] : options) {
      info.choices.push_back(name);
      if (option == value) info.defaultText = io::Json(name).dump();
    }
  }
  template <class T>
  void object(const char* key, T& value, io::Need) {
    CatalogBuilder section(m_out, pathOf(key));
    visit(section, value);
  }

 private:
  std::string pathOf(const char* key) const { return m_section.empty() ? key : m_section + "." + key; }

  ParamInfo& add(const char* key, ParamInfo::Kind kind, double value, std::string text, const io::Rule* rule,
                 const char* help) {
    // Every parameter says what it means: a field list without help is a programmer's slip.
    LEG_DEMAND(help && *help, "parameter without help text");
    ParamInfo info;
    info.key = pathOf(key);
    info.kind = kind;
    info.defaultValue = value;
    info.defaultText = std::move(text);
    info.help = help;
    if (rule) {
      info.min = rule->lo;
      info.max = rule->hi;
      info.minOpen = rule->loOpen;
      info.maxOpen = rule->hiOpen;
      info.unit = rule->unit;
    }
    m_out.push_back(std::move(info));
    return m_out.back();
  }

  std::vector<ParamInfo>& m_out;
  std::string m_section;
};

std::vector<ParamInfo> buildCatalog() {
  std::vector<ParamInfo> out;
  Params defaults = defaultParams();
  CatalogBuilder root(out, "");
  visit(root, defaults);
  return out;
}

// Levenshtein distance: insertions, deletions and substitutions.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string nameOf(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

}  // namespace

std::vector<std::string> similarParams(const std::string& key) {
  constexpr std::size_t kMaxEdits = 2;
  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (const ParamInfo& info : paramCatalog()) {
    // The distance is at least the difference in length: a long key is not compared letter by
    // letter (which takes its length times each key's).
    const std::size_t gap =
        key.size() > info.key.size() ? key.size() - info.key.size() : info.key.size() - key.size();
    const std::size_t d = gap > kMaxEdits ? kMaxEdits + 1 : editDistance(key, info.key);
    if (d <= kMaxEdits)
      ranked.emplace_back(d, info.key);
    else if (nameOf(info.key) == nameOf(key))
      ranked.emplace_back(kMaxEdits + 1, info.key);
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (auto& [distance, name] : ranked) out.push_back(std::move(name));
  return out;
}

const std::vector<ParamInfo>& paramCatalog() {
  static const std::vector<ParamInfo> catalog = buildCatalog();
  return catalog;
}

const ParamInfo* findParam(const std::string& key) {
  for (const ParamInfo& info : paramCatalog())
    if (info.key == key) return &info;
  return nullptr;
}

const ParamInfo& paramInfo(const std::string& key) {
  const ParamInfo* info = findParam(key);
  LEG_DEMAND(info != nullptr, "unknown parameter");
  return *info;
}

std::string describeValues(const ParamInfo& info) {
  switch (info.kind) {
    case ParamInfo::Kind::Flag: return "true or false";
    case ParamInfo::Kind::Choice: {
      std::string names;
      for (std::size_t i = 0; i < info.choices.size(); ++i)
        names += (i == 0 ? "" : i + 1 == info.choices.size() ? " or " : ", ") + info.choices[i];
      return names;
    }
    case ParamInfo::Kind::Number:
    case ParamInfo::Kind::Integer: break;
  }
  const std::string rule =
      io::describeRule(io::Rule{info.min, info.max, info.minOpen, info.maxOpen, info.unit.c_str()});
  return info.kind == ParamInfo::Kind::Integer ? "a whole number " + rule : rule;
}

}  // namespace leggen
