#include "state_json.h"

#include <cmath>
#include <limits>

#include "leggen/common/error.h"

namespace leggen::detail {

void stateError(const std::string& path, const std::string& problem) {
  throw InputError("optimizer state: " + (path.empty() ? std::string("/") : path) + ": " + problem);
}

const Json& stateField(const Json& object, const std::string& key, const std::string& path) {
  if (!object.is_object()) stateError(path, "must be an object");
  const auto it = object.find(key);
  if (it == object.end()) stateError(path + "/" + key, "is missing");
  return *it;
}

double readFinite(const Json& value, const std::string& path) {
  if (!value.is_number()) stateError(path, "must be a number");
  const double x = value.get<double>();
  if (!std::isfinite(x)) stateError(path, "must be finite");
  return x;
}

std::int64_t readInteger(const Json& value, const std::string& path, std::int64_t min) {
  if (!value.is_number_integer()) stateError(path, "must be an integer");
  if (value.is_number_unsigned() &&
      value.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    stateError(path, "is too large");
  }
  const std::int64_t x = value.get<std::int64_t>();
  if (x < min) stateError(path, "must be >= " + std::to_string(min) + ", got " + std::to_string(x));
  return x;
}

std::uint64_t readUnsigned(const Json& value, const std::string& path) {
  if (!value.is_number_unsigned()) stateError(path, "must be an unsigned integer");
  return value.get<std::uint64_t>();
}

bool readBool(const Json& value, const std::string& path) {
  if (!value.is_boolean()) stateError(path, "must be true or false");
  return value.get<bool>();
}

std::string readString(const Json& value, const std::string& path) {
  if (!value.is_string()) stateError(path, "must be a string");
  return value.get<std::string>();
}

std::vector<double> readNumbers(const Json& value, const std::string& path, std::size_t size) {
  if (!value.is_array()) stateError(path, "must be an array");
  if (size != std::string::npos && value.size() != size) {
    stateError(path, "must hold " + std::to_string(size) + " values, got " + std::to_string(value.size()));
  }
  std::vector<double> numbers;
  numbers.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    numbers.push_back(readFinite(value[i], path + "/" + std::to_string(i)));
  }
  return numbers;
}

Json numbersJson(const std::vector<double>& numbers) {
  Json array = Json::array();
  for (double x : numbers) array.push_back(x);
  return array;
}

Json textJson(std::string_view text) {
  Json value(Json::value_t::string);
  value.get_ref<Json::string_t&>().assign(text.data(), text.size());
  return value;
}

Json writeRngState(const Rng::State& state) {
  Json words = Json::array();
  for (std::uint64_t word : state) words.push_back(word);
  return words;
}

Rng::State readRngState(const Json& value, const std::string& path) {
  if (!value.is_array() || value.size() != 4) stateError(path, "must be an array of 4 words");
  Rng::State state{};
  for (std::size_t i = 0; i < 4; ++i) state[i] = readUnsigned(value[i], path + "/" + std::to_string(i));
  if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) {
    stateError(path, "must not be all zero (xoshiro256** would be stuck)");
  }
  return state;
}

Json writeIndividual(const Individual& individual) {
  Json value = Json::object();
  value["genes"] = numbersJson(individual.genes);
  value["fitness"] = individual.fitness;
  value["evaluated"] = individual.evaluated;
  // Only when present, so that single-objective states stay as they were written before.
  if (!individual.objectives.empty()) value["objectives"] = numbersJson(individual.objectives);
  if (individual.violation != 0.0) value["violation"] = individual.violation;
  return value;
}

Individual readIndividual(const Json& value, const std::string& path, std::size_t geneCount) {
  Individual individual;
  individual.genes = readNumbers(stateField(value, "genes", path), path + "/genes", geneCount);
  individual.fitness = readFinite(stateField(value, "fitness", path), path + "/fitness");
  individual.evaluated = readBool(stateField(value, "evaluated", path), path + "/evaluated");
  if (value.contains("objectives")) {
    individual.objectives = readNumbers(value["objectives"], path + "/objectives");
    if (individual.objectives.empty()) stateError(path + "/objectives", "must not be empty when present");
  }
  if (value.contains("violation")) {
    individual.violation = readFinite(value["violation"], path + "/violation");
    if (individual.violation <= 0.0) stateError(path + "/violation", "must be > 0 when present");
  }
  return individual;
}

std::vector<Individual> readIndividuals(const Json& value, const std::string& path, std::size_t geneCount) {
  if (!value.is_array() || value.empty()) stateError(path, "must be a non-empty array");
  std::vector<Individual> individuals;
  individuals.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    individuals.push_back(readIndividual(value[i], path + "/" + std::to_string(i), geneCount));
  }
  return individuals;
}

Json writeVector(const Eigen::VectorXd& v) {
  Json array = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) array.push_back(v(i));
  return array;
}

Eigen::VectorXd readVector(const Json& value, const std::string& path, std::size_t size) {
  const std::vector<double> numbers = readNumbers(value, path, size);
  return Eigen::Map<const Eigen::VectorXd>(numbers.data(), static_cast<Eigen::Index>(size));
}

Json writeMatrix(const Eigen::MatrixXd& m) {
  Json columns = Json::array();
  for (Eigen::Index j = 0; j < m.cols(); ++j) columns.push_back(writeVector(m.col(j)));
  return columns;
}

Eigen::MatrixXd readMatrix(const Json& value, const std::string& path, std::size_t rows, std::size_t cols) {
  if (!value.is_array() || value.size() != cols) {
    stateError(path, "must be an array of " + std::to_string(cols) + " columns");
  }
  Eigen::MatrixXd m(rows, cols);
  for (std::size_t j = 0; j < cols; ++j) {
    m.col(static_cast<Eigen::Index>(j)) = readVector(value[j], path + "/" + std::to_string(j), rows);
  }
  return m;
}

}  // namespace leggen::detail
