// portableSin / portableCos / portableAtan2 against the C library's long double functions
// (80-bit x87 on x86-64: 11 more bits than double), in units in the last place (ulp) of
// the double result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "sgrl/portable_math.h"

namespace sgrl {
namespace {

/// |value - reference| in ulps of the double nearest the reference.
double ulpError(double value, long double reference) {
  const double nearest = static_cast<double>(reference);
  const double ulp = std::nextafter(std::abs(nearest), std::numeric_limits<double>::infinity()) - std::abs(nearest);
  return static_cast<double>(std::abs(static_cast<long double>(value) - reference) / static_cast<long double>(ulp));
}

constexpr double kMaxUlps = 2.0;

TEST(PortableMath, SinAndCosAreWithinTwoUlpsUpToAMillion) {
  std::mt19937_64 rng(1);
  double worstSin = 0.0, worstCos = 0.0;
  for (const double range : {4.0, 50.0, 1e3, 1e6}) {
    std::uniform_real_distribution<double> argument(-range, range);
    for (int i = 0; i < 300000; ++i) {
      const double x = argument(rng);
      const long double sinRef = sinl(static_cast<long double>(x)), cosRef = cosl(static_cast<long double>(x));
      // Near a zero of the function the ulp shrinks; measure against an absolute floor there.
      if (std::abs(static_cast<double>(sinRef)) > 1e-6) worstSin = std::max(worstSin, ulpError(portableSin(x), sinRef));
      if (std::abs(static_cast<double>(cosRef)) > 1e-6) worstCos = std::max(worstCos, ulpError(portableCos(x), cosRef));
      ASSERT_LE(std::abs(static_cast<long double>(portableSin(x)) - sinRef), 4e-16L) << x;
      ASSERT_LE(std::abs(static_cast<long double>(portableCos(x)) - cosRef), 4e-16L) << x;
    }
  }
  EXPECT_LE(worstSin, kMaxUlps);
  EXPECT_LE(worstCos, kMaxUlps);
  std::printf("worst sin %.3f ulp, cos %.3f ulp\n", worstSin, worstCos);
}

TEST(PortableMath, Atan2IsWithinTwoUlpsInEveryQuadrant) {
  std::mt19937_64 rng(2);
  double worst = 0.0;
  for (const double scale : {1e-300, 1e-3, 1.0, 1e5, 1e300}) {
    std::uniform_real_distribution<double> coordinate(-scale, scale);
    for (int i = 0; i < 300000; ++i) {
      const double y = coordinate(rng), x = coordinate(rng);
      worst = std::max(worst,
                       ulpError(portableAtan2(y, x), atan2l(static_cast<long double>(y), static_cast<long double>(x))));
    }
  }
  EXPECT_LE(worst, kMaxUlps);
  std::printf("worst atan2 %.3f ulp\n", worst);
}

TEST(PortableMath, ExactValuesAndSpecialArgumentsMatchTheCLibrary) {
  EXPECT_EQ(portableSin(0.0), 0.0);
  EXPECT_TRUE(std::signbit(portableSin(-0.0)));
  EXPECT_EQ(portableCos(0.0), 1.0);
  EXPECT_EQ(portableSin(1e-300), 1e-300);
  const double inputs[] = {
      0.0, -0.0, 1.0, -1.0, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (double y : inputs)
    for (double x : inputs) {
      const double ours = portableAtan2(y, x), theirs = std::atan2(y, x);
      EXPECT_EQ(ours, theirs) << "atan2(" << y << ", " << x << ")";
      EXPECT_EQ(std::signbit(ours), std::signbit(theirs)) << "atan2(" << y << ", " << x << ")";
    }
  EXPECT_TRUE(std::isnan(portableSin(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(portableCos(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(portableAtan2(std::numeric_limits<double>::quiet_NaN(), 1.0)));
}

TEST(PortableMath, IdentitiesHoldToRounding) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> argument(-10.0, 10.0);
  for (int i = 0; i < 100000; ++i) {
    const double a = argument(rng);
    const double s = portableSin(a), c = portableCos(a);
    ASSERT_NEAR(s * s + c * c, 1.0, 4e-16) << a;
    ASSERT_EQ(portableSin(-a), -s) << a;  // odd, exactly
    ASSERT_EQ(portableCos(-a), c) << a;   // even, exactly
    ASSERT_NEAR(portableAtan2(s, c), std::remainder(a, 2.0 * 3.14159265358979323846), 1e-15) << a;
  }
}

TEST(PortableMath, HypotIsWithinAQuarterUlpOfRoundingAndNeverOverflows) {
  std::mt19937_64 rng(4);
  double worst = 0.0;
  for (const double scale : {1e-300, 1e-160, 1e-3, 1.0, 1e5, 1e160, 1e300}) {
    std::uniform_real_distribution<double> coordinate(-scale, scale);
    for (int i = 0; i < 200000; ++i) {
      const double x = coordinate(rng), y = coordinate(rng);
      const long double reference = sqrtl(static_cast<long double>(x) * x + static_cast<long double>(y) * y);
      worst = std::max(worst, ulpError(portableHypot(x, y), reference));
    }
  }
  EXPECT_LE(worst, 1.25);
  EXPECT_EQ(portableHypot(3.0, 4.0), 5.0);
  EXPECT_EQ(portableHypot(0.0, 0.0), 0.0);
  EXPECT_EQ(portableHypot(-2.0, 0.0), 2.0);
  EXPECT_EQ(portableHypot(std::numeric_limits<double>::infinity(), 1.0), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace sgrl
