#include "leggen/sim/fitness.h"

#include <cmath>

namespace leggen {

void SensorLog::add(const std::array<double, 3>& gyro, int contacts) {
  ++m_n;
  for (int a = 0; a < 3; ++a) {
    const double delta = gyro[a] - m_mean[a];
    m_mean[a] += delta / static_cast<double>(m_n);
    m_m2[a] += delta * (gyro[a] - m_mean[a]);
  }
  m_contactSum += contacts;
}

double SensorLog::instability() const {
  if (m_n == 0) return 0.0;
  return std::sqrt((m_m2[0] + m_m2[1] + m_m2[2]) / static_cast<double>(m_n));
}

double SensorLog::meanContacts() const {
  return m_n == 0 ? 0.0 : static_cast<double>(m_contactSum) / static_cast<double>(m_n);
}

double gaitFitness(double distance, double instability, double meanContacts, int legCount) {
  const double offHalf = meanContacts - legCount / 2.0;
  return distance / (1.0 + instability + offHalf * offHalf);
}

}  // namespace leggen
