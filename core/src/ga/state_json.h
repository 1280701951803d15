// Reading and writing the optimizers' checkpoint state (internal to the ga area).
//
// Readers validate as they go and throw InputError("optimizer state: <path>: <problem>"), where
// <path> is the JSON Pointer of the offending value, so a corrupt checkpoint names its fault.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "leggen/common/rng.h"
#include "leggen/ga/genome.h"

namespace leggen::detail {

using Json = nlohmann::json;

/// Throws InputError("optimizer state: <path>: <problem>").
[[noreturn]] void stateError(const std::string& path, const std::string& problem);

/// The member `key` of the object at `path`; throws if `object` is not an object or lacks it.
const Json& stateField(const Json& object, const std::string& key, const std::string& path);

double readFinite(const Json& value, const std::string& path);
std::int64_t readInteger(const Json& value, const std::string& path, std::int64_t min);
std::uint64_t readUnsigned(const Json& value, const std::string& path);
bool readBool(const Json& value, const std::string& path);
std::string readString(const Json& value, const std::string& path);
/// An array of finite numbers; `size` == npos accepts any length.
std::vector<double> readNumbers(const Json& value, const std::string& path,
                                std::size_t size = std::string::npos);

// Writers build arrays element by element and strings from string_t: constructing a json from a
// std::vector or std::string directly trips a GCC 12 false -Warray-bounds inside nlohmann/json
// when JSON_DIAGNOSTICS is on.
Json numbersJson(const std::vector<double>& numbers);
Json textJson(std::string_view text);

Json writeRngState(const Rng::State& state);
Rng::State readRngState(const Json& value, const std::string& path);

Json writeIndividual(const Individual& individual);
Individual readIndividual(const Json& value, const std::string& path, std::size_t geneCount);
std::vector<Individual> readIndividuals(const Json& value, const std::string& path, std::size_t geneCount);

Json writeVector(const Eigen::VectorXd& v);
Eigen::VectorXd readVector(const Json& value, const std::string& path, std::size_t size);
/// Matrices are stored column by column as an array of columns.
Json writeMatrix(const Eigen::MatrixXd& m);
Eigen::MatrixXd readMatrix(const Json& value, const std::string& path, std::size_t rows, std::size_t cols);

}  // namespace leggen::detail
