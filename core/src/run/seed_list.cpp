#include "leggen/run/seed_list.h"

#include <algorithm>
#include <charconv>
#include <set>

#include "leggen/common/error.h"

namespace leggen {
namespace {

constexpr std::uint64_t kMostSeeds = 100000;  // a typo's "1-1000000000" would plan a billion runs
constexpr std::uint64_t kLargestSeed = 9223372036854775807ull;  // a run's seed is at most 2^63 − 1

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::uint64_t seedOf(const std::string& word) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (word.empty() || error != std::errc() || end != word.data() + word.size())
    throw InputError("seeds: '" + word + "' is not a whole number");
  if (value > kLargestSeed)
    throw InputError("seeds: at most " + std::to_string(kLargestSeed) + ", got " + word);
  return value;
}

}  // namespace

std::vector<std::uint64_t> parseSeedList(const std::string& text) {
  const std::string all = trim(text);
  if (all.empty()) throw InputError("seeds: none given (e.g. 10 for seeds 1 to 10, or 3, 7, 11-15)");
  if (all.find_first_of(",-") == std::string::npos) {  // a count
    const std::uint64_t n = seedOf(all);
    if (n == 0) throw InputError("seeds: a count of seeds is 1 or more (seeds 1 to n), got 0");
    if (n > kMostSeeds) throw InputError("seeds: at most " + std::to_string(kMostSeeds) + ", got " + all);
    std::vector<std::uint64_t> seeds(n);
    for (std::uint64_t i = 0; i < n; ++i) seeds[i] = i + 1;
    return seeds;
  }
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  std::size_t start = 0;
  while (start <= all.size()) {
    const std::size_t comma = std::min(all.find(',', start), all.size());
    const std::string item = trim(all.substr(start, comma - start));
    start = comma + 1;
    const std::size_t dash = item.find('-');
    const std::uint64_t first = seedOf(trim(item.substr(0, dash)));
    const std::uint64_t last = dash == std::string::npos ? first : seedOf(trim(item.substr(dash + 1)));
    if (last < first) throw InputError("seeds: the range " + item + " runs backwards");
    if (last - first >= kMostSeeds || seeds.size() + (last - first) >= kMostSeeds)
      throw InputError("seeds: at most " + std::to_string(kMostSeeds));
    for (std::uint64_t s = first; s <= last; ++s) {
      if (!seen.insert(s).second) throw InputError("seeds: " + std::to_string(s) + " is given twice");
      seeds.push_back(s);
    }
  }
  return seeds;
}

std::string seedListText(const std::vector<std::uint64_t>& seeds) {
  bool isCount = !seeds.empty();
  for (std::size_t i = 0; i < seeds.size(); ++i) isCount = isCount && seeds[i] == i + 1;
  if (isCount && seeds.size() > 1) return "1-" + std::to_string(seeds.size());
  std::string text;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!text.empty()) text += ", ";
    text += std::to_string(seeds[i]);
    if (j > i) text += "-" + std::to_string(seeds[j]);
    i = j + 1;
  }
  // A lone seed reads as a count: written as a range of one, it stays that seed.
  if (seeds.size() == 1 && seeds[0] != 1) text += "-" + std::to_string(seeds[0]);
  return text;
}

}  // namespace leggen
