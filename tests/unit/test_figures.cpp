// One rounding for the figures a person reads (core/common/figures.h): ties away from zero, on the
// value as stored. A robustness of k of 16 tries ties at two places whenever k is 2 mod 4.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "core/common/figures.h"

namespace semgrasp {
namespace {

TEST(Figures, TiesOfSixteenTriesRoundAwayFromZero) {
  EXPECT_EQ(fixedFigure(0.625, 2), "0.63");  // printf says 0.62
  EXPECT_EQ(fixedFigure(0.125, 2), "0.13");  // printf says 0.12
  EXPECT_EQ(fixedFigure(0.375, 2), "0.38");
  EXPECT_EQ(fixedFigure(0.875, 2), "0.88");
  EXPECT_EQ(fixedFigure(0.0625, 2), "0.06");  // not a tie at two places
  EXPECT_EQ(fixedFigure(0.0625, 3), "0.063");
  EXPECT_EQ(fixedFigure(0.03125, 4), "0.0313");
  EXPECT_EQ(fixedFigure(-0.625, 2), "-0.63");
  EXPECT_EQ(fixedFigure(2.5, 0), "3");
  EXPECT_EQ(fixedFigure(1.0, 2), "1.00");
  EXPECT_EQ(fixedFigure(0.0, 4), "0.0000");
}

// 1.005 and 0.285 are stored a little below their decimal ties, so they are not ties.
TEST(Figures, ANearTieIsNotATie) {
  EXPECT_EQ(fixedFigure(1.005, 2), "1.00");
  EXPECT_EQ(fixedFigure(0.285, 2), "0.28");
  EXPECT_EQ(fixedFigure(std::nextafter(0.625, 0.0), 2), "0.62");
  EXPECT_EQ(fixedFigure(std::nextafter(0.625, 1.0), 2), "0.63");
  EXPECT_EQ(fixedFigure(0.9999, 2), "1.00");
}

// Every k/64 at 0 to 5 places, against whole-number arithmetic: k * 10^d / 64, ties up.
TEST(Figures, EverySixtyFourthMatchesExactArithmetic) {
  for (long long k = 0; k <= 128; ++k) {
    long long unit = 1;
    for (int d = 0; d <= 5; unit *= 10, ++d) {
      const long long n = (2 * k * unit + 64) / 128;  // floor(k * unit / 64 + 1/2)
      char want[48];
      if (d == 0) {
        std::snprintf(want, sizeof want, "%lld", n);
      } else {
        std::snprintf(want, sizeof want, "%lld.%0*lld", n / unit, d, n % unit);
      }
      EXPECT_EQ(fixedFigure(static_cast<double>(k) / 64.0, d), want) << k << "/64 at " << d << " places";
    }
  }
}

// Off the ties it is printf's own figure (both round to nearest), so nothing else changes.
TEST(Figures, OffTiesItIsPrintfsFigure) {
  std::mt19937_64 rng(21);  // seeded, as every test's random numbers
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int i = 0; i < 100000; ++i) {
    const double v = u(rng);
    const int d = i % 6;
    char want[32];
    std::snprintf(want, sizeof want, "%.*f", d, v);
    ASSERT_EQ(fixedFigure(v, d), want) << v;
  }
  EXPECT_EQ(fixedFigure(std::numeric_limits<double>::infinity(), 2), "inf");
  EXPECT_EQ(fixedFigure(1e20, 2), "100000000000000000000.00");
}

}  // namespace
}  // namespace semgrasp
