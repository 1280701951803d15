// The paper's sensors and fitness (docs/method.md). Symbols as in the paper:
//   D  distance, m: final body x minus start body x (negative when walking backwards);
//   G  instability, rad/s: G = sqrt((Σ(x_i − x̄)² + Σ(y_i − ȳ)² + Σ(z_i − z̄)²) / N) over the
//      gyroscope's N readings (x_i, y_i, z_i);
//   B  mean number of endpoints on the ground: B = Σ b_i / N;
//   F  fitness: F = D / (1 + G + (B − L/2)²), L the number of legs.
#pragma once

#include <array>

namespace leggen {

/// Accumulates the gyroscope and contact samples of one walk, without storing them (Welford's
/// running sums, so G is exact to rounding however long the walk).
class SensorLog {
 public:
  /// Adds one sample: gyroscope reading (rad/s) and the number of endpoints touching the ground.
  void add(const std::array<double, 3>& gyro, int contacts);

  long count() const { return m_n; }
  /// G; 0 when there are no samples.
  double instability() const;
  /// B; 0 when there are no samples.
  double meanContacts() const;

 private:
  long m_n = 0;
  std::array<double, 3> m_mean{};
  std::array<double, 3> m_m2{};  // Σ (v − mean)², per axis
  long m_contactSum = 0;
};

/// F = D / (1 + G + (B − L/2)²).
double gaitFitness(double distance, double instability, double meanContacts, int legCount);

}  // namespace leggen
