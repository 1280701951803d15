#include "leggen/stats/descriptive.h"

#include <algorithm>
#include <cmath>

#include "leggen/common/assert.h"

namespace leggen {
namespace {

bool allFinite(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// A sorted copy, after checking the order-statistics preconditions.
std::vector<double> sortedCopy(std::span<const double> values) {
  LEG_DEMAND(!values.empty(), "order statistics need at least one value");
  LEG_DEMAND(allFinite(values), "order statistics need finite values");
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

// Type 7 quantile of values already sorted ascending.
double sortedQuantile(const std::vector<double>& sorted, double p) {
  LEG_DEMAND(p >= 0.0 && p <= 1.0, "a quantile needs 0 <= p <= 1");
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

}  // namespace

double mean(std::span<const double> values) {
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double sampleStdDev(std::span<const double> values) {
  if (values.size() < 2) return 0.0;
  // Two passes: squared deviations from the mean, not E[x^2] - E[x]^2.
  const double m = mean(values);
  double squares = 0.0;
  for (double v : values) squares += (v - m) * (v - m);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

double minimum(std::span<const double> values) {
  LEG_DEMAND(!values.empty(), "minimum of an empty sample");
  return *std::min_element(values.begin(), values.end());
}

double maximum(std::span<const double> values) {
  LEG_DEMAND(!values.empty(), "maximum of an empty sample");
  return *std::max_element(values.begin(), values.end());
}

double quantile(std::span<const double> values, double p) { return sortedQuantile(sortedCopy(values), p); }

double median(std::span<const double> values) { return quantile(values, 0.5); }

Summary summarize(std::span<const double> values) {
  if (values.empty()) return {};
  const std::vector<double> sorted = sortedCopy(values);
  Summary summary;
  summary.count = values.size();
  summary.mean = mean(values);
  summary.sampleStdDev = sampleStdDev(values);
  summary.min = sorted.front();
  summary.median = sortedQuantile(sorted, 0.5);
  summary.max = sorted.back();
  return summary;
}

BoxplotStats computeBoxplot(std::span<const double> values) {
  const std::vector<double> sorted = sortedCopy(values);
  BoxplotStats box;

  // The box: quartiles and median.
  box.q1 = sortedQuantile(sorted, 0.25);
  box.median = sortedQuantile(sorted, 0.5);
  box.q3 = sortedQuantile(sorted, 0.75);

  // The fences, 1.5 IQR beyond the box.
  box.lowerFence = box.q1 - kWhiskerIqrFactor * box.iqr();
  box.upperFence = box.q3 + kWhiskerIqrFactor * box.iqr();

  // Whiskers end at the most extreme values inside the fences; the values beyond are outliers.
  // Some value always lies in [q1, q3] (for n >= 3 sorted[floor((n-1)/4) + 1] does), so both
  // whiskers exist.
  const auto first = std::lower_bound(sorted.begin(), sorted.end(), box.lowerFence);
  const auto last = std::upper_bound(sorted.begin(), sorted.end(), box.upperFence);
  LEG_ASSERT(first < last, "no value inside the boxplot fences");
  box.lowerWhisker = *first;
  box.upperWhisker = *(last - 1);
  box.outliers.assign(sorted.begin(), first);
  box.outliers.insert(box.outliers.end(), last, sorted.end());
  return box;
}

}  // namespace leggen
