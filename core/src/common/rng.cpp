#include "leggen/common/rng.h"

#include <cmath>

#include "leggen/common/assert.h"

namespace leggen {
namespace {

std::uint64_t splitMix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

Rng::Rng(std::uint64_t seed) {
  for (std::uint64_t& word : m_state) word = splitMix64(seed);
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(m_state[1] * 5, 7) * 9;
  const std::uint64_t t = m_state[1] << 17;
  m_state[2] ^= m_state[0];
  m_state[3] ^= m_state[1];
  m_state[1] ^= m_state[2];
  m_state[0] ^= m_state[3];
  m_state[2] ^= t;
  m_state[3] = rotl(m_state[3], 45);
  return result;
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) {
  LEG_ASSERT(lo <= hi, "uniform(lo, hi) needs lo <= hi");
  const double value = lo + (hi - lo) * uniform();
  return value < hi ? value : lo;  // guard against rounding up to hi
}

std::uint64_t Rng::below(std::uint64_t n) {
  LEG_DEMAND(n > 0, "below(n) needs n > 0");
  const std::uint64_t limit = (0 - n) % n;  // 2^64 mod n: draws below it would bias the result
  for (;;) {
    const std::uint64_t x = next();
    if (x >= limit) return x % n;
  }
}

bool Rng::bernoulli(double p) {
  if (p <= 0.0) return false;
  if (p >= 1.0) return true;
  return uniform() < p;
}

double Rng::gaussian() {
  for (;;) {
    const double u = 2.0 * uniform() - 1.0;
    const double v = 2.0 * uniform() - 1.0;
    const double s = u * u + v * v;
    if (s > 0.0 && s < 1.0) return u * std::sqrt(-2.0 * std::log(s) / s);
  }
}

std::uint64_t Rng::deriveSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t x = seed;
  std::uint64_t h = splitMix64(x);
  for (std::uint64_t part : {a, b, c}) {
    x = h ^ (part + 0x632be59bd9b4e019ULL);
    h = splitMix64(x);
  }
  return h;
}

}  // namespace leggen
