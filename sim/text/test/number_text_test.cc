// number_text against glibc's printf and strtod, an independent
// implementation of the same forms: the %g and %e texts byte for byte, the
// sweeps' round-trip form as the loop over %.15g..%.17g it replaced, and the
// shortest form by reading back (and no printf form that reads back being
// shorter).
#include "sim/text/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace marsim {
namespace {

std::string printf_text(const char* format, int digits, double x) {
  char b[512];
  std::snprintf(b, sizeof b, format, digits, x);
  return b;
}

// The sweeps' columns before sim/text: printf and strtod.
std::string printf_round_trip(double v) {
  if (std::isnan(v)) return "nan";
  std::string s;
  for (int digits = 15; digits <= 17; ++digits) {
    s = printf_text("%.*g", digits, v);
    if (std::strtod(s.c_str(), nullptr) == v) break;
  }
  return s;
}

// Random bit patterns (every exponent), a uniform spread, and the edges.
std::vector<double> samples() {
  std::mt19937_64 rng(20);
  std::vector<double> xs;
  for (int i = 0; i < 40000; ++i) {
    const std::uint64_t u = rng();
    double x;
    std::memcpy(&x, &u, sizeof x);
    if (std::isfinite(x)) xs.push_back(x);
  }
  std::uniform_real_distribution<double> spread(-1e6, 1e6);
  for (int i = 0; i < 40000; ++i) xs.push_back(spread(rng));
  for (int e = -30; e <= 30; ++e)
    for (double m : {1.0, 1.5, 2.5, 7.0, 123.0}) xs.push_back(m * std::pow(10.0, e));
  for (double x : {0.0, -0.0, 0.1, 0.3, 1e15, 1e16, 1e17, 1e21, 1e22, 123456789012345678.0,
                   std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::min(), -std::numeric_limits<double>::max()})
    xs.push_back(x);
  return xs;
}

TEST(NumberText, SignificantIsPrintfsG) {
  long differ = 0;
  for (double x : samples())
    for (int digits : {6, 9, 12, 15, 17})
      if (significant_text(x, digits) != printf_text("%.*g", digits, x) && differ++ < 5)
        ADD_FAILURE() << significant_text(x, digits) << " vs printf " << printf_text("%.*g", digits, x);
  EXPECT_EQ(differ, 0);
}

TEST(NumberText, ScientificIsPrintfsE) {
  for (double x : samples())
    ASSERT_EQ(significant_text(x, 6, std::chars_format::scientific), printf_text("%.*e", 6, x)) << x;
}

TEST(NumberText, RoundTripIsTheSweepsForm) {
  for (double x : samples()) ASSERT_EQ(round_trip_text(x), printf_round_trip(x)) << x;
  EXPECT_EQ(round_trip_text(std::nan("")), "nan");
  EXPECT_EQ(round_trip_text(HUGE_VAL), "inf");
  EXPECT_EQ(round_trip_text(-HUGE_VAL), "-inf");
  EXPECT_EQ(round_trip_text(0.1), "0.1");
  EXPECT_EQ(round_trip_text(0.1 + 0.2), "0.30000000000000004");
}

// Reads back, and no printf %g or %e form that reads back is shorter.
TEST(NumberText, ShortestReadsBackAndNoPrintfFormIsShorter) {
  const std::vector<double> xs = samples();
  for (size_t i = 0; i < xs.size(); i += 10) {  // every 10th: 34 printf forms each
    const double x = xs[i];
    const std::string s = shortest_text(x);
    ASSERT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
    for (int digits = 1; digits <= 17; ++digits)
      for (const char* format : {"%.*g", "%.*e"}) {
        const std::string t = printf_text(format, format[3] == 'g' ? digits : digits - 1, x);
        if (std::strtod(t.c_str(), nullptr) == x) {
          ASSERT_LE(s.size(), t.size()) << s << " vs " << t;
        }
      }
  }
  EXPECT_EQ(shortest_text(390.3520269110426), "390.3520269110426");
  EXPECT_EQ(shortest_text(100000.0), "1e+05");  // fewer characters than 100000
  EXPECT_EQ(shortest_text(100000.0, std::chars_format::fixed), "100000");
}

}  // namespace
}  // namespace marsim
