// The count check before decoding: real messages pass; a count beyond the
// bytes that follow, a negative one, or a buffer too short to hold the
// counts fails, so the decoder never sizes a vector by it.
#include "lockstep/counts.h"

#include <gtest/gtest.h>

#include <vector>

namespace marsim::lockstep {
namespace {

template <class Msg>
std::vector<unsigned char> encoded(const Msg& m) {
  std::vector<unsigned char> b(static_cast<size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

void put_int32(std::vector<unsigned char>& b, size_t at, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<unsigned char>(u >> (24 - 8 * i));
}

template <class Msg>
bool fits(const std::vector<unsigned char>& b) {
  return counts_fit(static_cast<const Msg*>(nullptr), b.data(), b.size());
}

TEST(CountsFit, TaylorStepsWithTheirCoefficientsPassAndInflatedCountsFail) {
  taylor_step_t s{};
  s.n_vars = 7;
  s.order = 2;
  s.n_coefficients = 21;
  s.coefficients.assign(21, 1.5);
  s.kind = "hermite5";
  std::vector<unsigned char> b = encoded(s);
  EXPECT_TRUE(fits<taylor_step_t>(b));
  // n_coefficients, just before the array and the kind (length, 8 bytes, NUL).
  const size_t at = b.size() - (4 + 8 + 1) - 21 * 8 - 4;
  put_int32(b, at, 22);
  EXPECT_FALSE(fits<taylor_step_t>(b));
  put_int32(b, at, 0x7fffffff);
  EXPECT_FALSE(fits<taylor_step_t>(b));
  put_int32(b, at, -1);
  EXPECT_FALSE(fits<taylor_step_t>(b));
  put_int32(b, at, 21);
  EXPECT_TRUE(fits<taylor_step_t>(b));
  put_int32(b, b.size() - 13, 0x7fffffff);  // the kind's length
  EXPECT_FALSE(fits<taylor_step_t>(b));
  put_int32(b, b.size() - 13, 10);  // one byte more than there is
  EXPECT_FALSE(fits<taylor_step_t>(b));
  b.resize(10);
  EXPECT_FALSE(fits<taylor_step_t>(b));
}

TEST(CountsFit, AtmosphereModelsWithSectionsPassAndInflatedCountsFail) {
  atmosphere_model_t m{};
  m.n_sections = 2;
  m.h_lo_m = {0, 1e4};
  m.h_hi_m = {1e4, 2e4};
  m.t_mid_m = m.t_half_m = m.ln_rho_mid_m = m.ln_rho_half_m = {1, 2};
  m.t_degree = m.ln_rho_degree = {1, 1};
  m.n_coefficients = 8;
  m.coefficients.assign(8, 0.25);
  std::vector<unsigned char> b = encoded(m);
  EXPECT_TRUE(fits<atmosphere_model_t>(b));
  std::vector<unsigned char> c = b;
  put_int32(c, b.size() - 8 * 8 - 4, 9);  // n_coefficients one too many
  EXPECT_FALSE(fits<atmosphere_model_t>(c));
  atmosphere_model_t empty{};
  const size_t sections_at = encoded(empty).size() - 8;
  c = b;
  put_int32(c, sections_at, 1 << 30);
  EXPECT_FALSE(fits<atmosphere_model_t>(c));
  put_int32(c, sections_at, -5);
  EXPECT_FALSE(fits<atmosphere_model_t>(c));
  EXPECT_TRUE(fits<atmosphere_model_t>(encoded(empty)));
}

}  // namespace
}  // namespace marsim::lockstep
