// Seeds as a person types them: "10" is seeds 1 to 10 (as an experiment-set file's count and
// `batch --seeds 10` say), "3, 7, 11-15" names them one by one or by ranges.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace leggen {

/// The seeds `text` names, in the order given, each once (a seed is within [0, 2^63 − 1], as a
/// run's). @throws InputError saying what is wrong (not a number, a reversed range, a repeated
/// seed, a count of 0).
std::vector<std::uint64_t> parseSeedList(const std::string& text);

/// A text that parseSeedList reads back as `seeds`, runs written as ranges ("1-10", "3, 7, 11-15").
std::string seedListText(const std::vector<std::uint64_t>& seeds);

}  // namespace leggen
