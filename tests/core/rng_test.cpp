#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sslkit {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs |= x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, UniformAndNormalMoments) {
  Rng r(7);
  double sum = 0, sum2 = 0, usum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    usum += u;
    double g = r.normal();
    sum += g;
    sum2 += g * g;
  }
  EXPECT_NEAR(usum / n, 0.5, 0.01);
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
}

TEST(Rng, DerivedStreamsAreIndependentAndStable) {
  Rng a = Rng::derive(5, 1), b = Rng::derive(5, 2), a2 = Rng::derive(5, 1);
  EXPECT_NE(a.next(), b.next());
  a = Rng::derive(5, 1);
  EXPECT_EQ(a.next(), a2.next());
}

}  // namespace sslkit
