#include "leggen/ga/bound_penalty.h"

#include <algorithm>
#include <cmath>

#include "leggen/common/assert.h"

namespace leggen {
namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

double cmaPercentile(std::vector<double> values, double p) {
  LEG_DEMAND(!values.empty(), "a percentile needs at least one value");
  std::sort(values.begin(), values.end());
  const auto n = static_cast<double>(values.size());
  if (p <= 100.0 * 0.5 / n) return values.front();
  if (p >= 100.0 * (n - 0.5) / n) return values.back();
  // Largest i (1-based) whose available percentile 100 (i - 0.5) / N is below p, then interpolate.
  const auto available = [n](std::size_t i) { return 100.0 * (static_cast<double>(i) - 0.5) / n; };
  std::size_t i = 1;
  while (i + 1 <= values.size() && p > available(i + 1)) ++i;
  const double lo = values[i - 1];
  const double hi = values[i];
  return lo + (hi - lo) * (p - available(i)) / (available(i + 1) - available(i));
}

BoundPenalty::BoundPenalty(std::size_t n) : m_weights(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n))) {}

std::vector<double> BoundPenalty::penalise(const std::vector<double>& raw, const Eigen::MatrixXd& x,
                                           const Eigen::MatrixXd& xValid, const Eigen::VectorXd& mean,
                                           const Eigen::VectorXd& meanOld, const Eigen::MatrixXd& covariance,
                                           double sigma, double muEff, int generation) {
  const std::size_t lambda = raw.size();
  LEG_DEMAND(static_cast<std::size_t>(x.cols()) == lambda && x.rows() == m_weights.size(),
             "BoundPenalty: sample matrix does not match");
  recordDelta(raw, covariance, sigma, lambda);
  adaptWeights(mean, meanOld, covariance, sigma, muEff, generation);

  // Penalised values: raw + sum_i gamma_i (x~_i - x_i)^2.
  std::vector<double> selection(raw);
  for (std::size_t k = 0; k < lambda; ++k) {
    const auto col = static_cast<Eigen::Index>(k);
    selection[k] += m_weights.dot((xValid.col(col) - x.col(col)).cwiseAbs2());
  }
  return selection;
}

void BoundPenalty::recordDelta(const std::vector<double>& raw, const Eigen::MatrixXd& covariance,
                               double sigma, std::size_t lambda) {
  const auto n = static_cast<double>(m_weights.size());
  const double meanDiagC = covariance.diagonal().mean();
  double delta = (cmaPercentile(raw, 75.0) - cmaPercentile(raw, 25.0)) / n / meanDiagC / (sigma * sigma);
  // Catch non-sensible values as cmaes.m does.
  if (!std::isfinite(delta)) {
    delta = *std::max_element(m_deltaHistory.begin(), m_deltaHistory.end());
  } else if (delta == 0.0) {
    double smallestPositive = 0.0;
    for (double d : m_deltaHistory) {
      if (d > 0.0 && (smallestPositive == 0.0 || d < smallestPositive)) smallestPositive = d;
    }
    delta = smallestPositive;
  } else if (!m_validDeltaSeen) {
    m_deltaHistory.clear();
    m_validDeltaSeen = true;
  }
  // Keep the last 20 + 3n/lambda values.
  if (static_cast<double>(m_deltaHistory.size()) >= 20.0 + 3.0 * n / static_cast<double>(lambda)) {
    m_deltaHistory.erase(m_deltaHistory.begin());
  }
  m_deltaHistory.push_back(delta);
}

void BoundPenalty::adaptWeights(const Eigen::VectorXd& mean, const Eigen::VectorXd& meanOld,
                                const Eigen::MatrixXd& covariance, double sigma, double muEff,
                                int generation) {
  // How far the mean lies outside the box, per coordinate.
  const Eigen::VectorXd outside = mean - mean.cwiseMax(0.0).cwiseMin(1.0);
  if ((outside.array() == 0.0).all()) return;
  const Eigen::VectorXd diagC = covariance.diagonal();
  const auto n = static_cast<double>(m_weights.size());

  // Initial weights, scaled by each coordinate's share of the variance.
  if (m_initialPhase) {
    const double start = 2.0002 * median(m_deltaHistory);
    m_weights = start * diagC.mean() * diagC.cwiseInverse();
    if (m_validDeltaSeen && generation > 2) m_initialPhase = false;
  }
  // Increase a weight while the mean is far outside in that coordinate and still moving away.
  const double far = 3.0 * std::max(1.0, std::sqrt(n) / muEff) * sigma;
  const double factor = std::pow(1.2, std::max(1.0, muEff / 10.0 / n));
  for (Eigen::Index i = 0; i < m_weights.size(); ++i) {
    const double tx = outside(i);
    const double moving = mean(i) - meanOld(i);
    const bool movingAway = (tx > 0.0 && moving > 0.0) || (tx < 0.0 && moving < 0.0);
    if (tx != 0.0 && std::abs(tx) > far * std::sqrt(diagC(i)) && movingAway) m_weights(i) *= factor;
  }
}

void BoundPenalty::restore(Eigen::VectorXd weights, std::vector<double> deltaHistory, bool validDeltaSeen,
                           bool initialPhase) {
  LEG_DEMAND(weights.size() == m_weights.size(), "BoundPenalty::restore: wrong dimension");
  LEG_DEMAND(!deltaHistory.empty(), "BoundPenalty::restore: empty history");
  m_weights = std::move(weights);
  m_deltaHistory = std::move(deltaHistory);
  m_validDeltaSeen = validDeltaSeen;
  m_initialPhase = initialPhase;
}

}  // namespace leggen
