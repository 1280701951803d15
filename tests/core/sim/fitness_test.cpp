#include "leggen/sim/fitness.h"

#include <gtest/gtest.h>

#include <cmath>

namespace leggen {
namespace {

// Hand-worked example. Gyroscope samples (x, y, z):
//   (1, 2, 0), (3, 2, 0), (2, -1, 3), (2, 1, -3)
// Means: x̄ = 2, ȳ = 1, z̄ = 0.
// Σ(x−x̄)² = 1 + 1 + 0 + 0 = 2;  Σ(y−ȳ)² = 1 + 1 + 4 + 0 = 6;  Σ(z−z̄)² = 0 + 0 + 9 + 9 = 18.
// G = sqrt((2 + 6 + 18) / 4) = sqrt(6.5). Contacts 2, 3, 1, 2: B = 8 / 4 = 2.
TEST(FitnessTest, InstabilityAndContactsOfHandMadeSamples) {
  SensorLog log;
  log.add({1, 2, 0}, 2);
  log.add({3, 2, 0}, 3);
  log.add({2, -1, 3}, 1);
  log.add({2, 1, -3}, 2);
  EXPECT_EQ(log.count(), 4);
  EXPECT_NEAR(log.instability(), std::sqrt(6.5), 1e-15);
  EXPECT_DOUBLE_EQ(log.meanContacts(), 2.0);
}

TEST(FitnessTest, SteadyGyroscopeHasZeroInstability) {
  SensorLog log;
  for (int i = 0; i < 100000; ++i) log.add({0.3, -1.7, 2.9}, 4);
  EXPECT_EQ(log.instability(), 0.0);
  EXPECT_EQ(log.meanContacts(), 4.0);
}

TEST(FitnessTest, EmptyLogIsZero) {
  SensorLog log;
  EXPECT_EQ(log.instability(), 0.0);
  EXPECT_EQ(log.meanContacts(), 0.0);
}

// F = D / (1 + G + (B − L/2)²).
TEST(FitnessTest, FitnessFormula) {
  // Four legs, two down on average: the contact term vanishes. 1.5 / (1 + 0.5) = 1.
  EXPECT_DOUBLE_EQ(gaitFitness(1.5, 0.5, 2.0, 4), 1.0);
  // Six legs, B = 5: (5 − 3)² = 4. 2.0 / (1 + 0.5 + 4) = 0.363636...
  EXPECT_DOUBLE_EQ(gaitFitness(2.0, 0.5, 5.0, 6), 2.0 / 5.5);
  // Walking backwards gives negative fitness: −3 / (1 + 2 + 0) = −1.
  EXPECT_DOUBLE_EQ(gaitFitness(-3.0, 2.0, 3.0, 6), -1.0);
  // The worked example above, four legs, D = 1.5: 1.5 / (1 + sqrt(6.5)).
  EXPECT_NEAR(gaitFitness(1.5, std::sqrt(6.5), 2.0, 4), 1.5 / (1.0 + 2.5495097567963922), 1e-15);
}

}  // namespace
}  // namespace leggen
