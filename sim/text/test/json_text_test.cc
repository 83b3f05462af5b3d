// json_text: nlohmann's layout, numbers in the shortest form that reads
// back to the same double (checked by strtod and by one digit fewer not
// reading back), whole numbers with ".0", non-finite as null.
#include "sim/text/json_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

namespace marsim {
namespace {

int significant_digits(const std::string& s) {
  std::string m = s.substr(0, s.find('e'));
  std::string d;
  for (char c : m)
    if (c >= '0' && c <= '9') d += c;
  const size_t a = d.find_first_not_of('0'), b = d.find_last_not_of('0');
  return a == std::string::npos ? 1 : static_cast<int>(b - a + 1);
}

// x's printed form reads back to x, and no form with a digit fewer does.
void expect_shortest(double x) {
  const std::string s = shortest_number(x);
  EXPECT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
  const int n = significant_digits(s);
  if (n > 1) {
    char shorter[64];
    std::snprintf(shorter, sizeof shorter, "%.*g", n - 1, x);
    EXPECT_NE(std::strtod(shorter, nullptr), x) << s << " could be " << shorter;
  }
}

TEST(JsonText, NumbersAreTheShortestThatReadBack) {
  // nlohmann's dump prints this one with a digit more (390.35202691104263).
  EXPECT_EQ(shortest_number(390.3520269110426), "390.3520269110426");
  EXPECT_EQ(shortest_number(0.01922036537105487), "0.01922036537105487");
  EXPECT_EQ(shortest_number(20.0), "20.0");
  EXPECT_EQ(shortest_number(1e-15), "1e-15");
  EXPECT_EQ(shortest_number(std::nan("")), "null");
  EXPECT_EQ(shortest_number(HUGE_VAL), "null");
  for (double x : {0.1, 1.0 / 3, 4.282837e13, -3396.0e3, 5e-324, std::numeric_limits<double>::max()})
    expect_shortest(x);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (std::isfinite(x)) expect_shortest(x);
  }
}

TEST(JsonText, NlohmannsLayoutAndValues) {
  nlohmann::ordered_json j;
  j["schema"] = "a \"quoted\"\n name";
  j["n"] = 25;
  j["flag"] = true;
  j["none"] = nullptr;
  j["empty_object"] = nlohmann::ordered_json::object();
  j["empty_array"] = nlohmann::ordered_json::array();
  j["list"] = {1, 2, {{"k", "v"}}};
  j["nested"] = {{"a", {{"b", "c"}}}};
  EXPECT_EQ(json_text(j), j.dump(2));  // no doubles: byte for byte nlohmann's
  j["x"] = 390.3520269110426;
  j["v"] = {0.1, -2.5e-300};
  const auto back = nlohmann::ordered_json::parse(json_text(j));
  EXPECT_EQ(back, j);
  EXPECT_NE(json_text(j).find("\"x\": 390.3520269110426,"), std::string::npos) << json_text(j);
}

}  // namespace
}  // namespace marsim
