// The atmosphere model message round-trips through LCM encoding unchanged,
// and the profile rebuilt from it is the profile that was sent, to the bit.
#include <gtest/gtest.h>

#include <vector>

#include "atmosphere/grid.h"
#include "atmosphere/table.h"
#include "atmosphere/lcm/atmosphere_codec.h"

namespace marsim::net {
namespace {

TEST(AtmosphereMessage, RoundTripsThroughEncodeAndDecode) {
  const auto cols = atmosphere::read_table(std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt");
  const atmosphere::Grid grid(cols, atmosphere::GridOptions{}, "shipped");
  const atmosphere::Profile p = *grid.at(18.44, 77.45).profile;
  atmosphere_model_t m = to_message(p);
  m.run_id = 42;
  m.frame = 7;
  m.table_checksum = 123456789;
  m.latitude_deg = 18.44;
  std::vector<unsigned char> buf(m.getEncodedSize());
  ASSERT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  atmosphere_model_t back;
  ASSERT_EQ(back.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  EXPECT_EQ(back.run_id, 42);
  EXPECT_EQ(back.frame, 7);
  EXPECT_EQ(back.table_checksum, 123456789);
  EXPECT_EQ(back.n_sections, p.num_sections());
  EXPECT_EQ(back.coefficients, m.coefficients);
  EXPECT_EQ(back.h_lo_m, m.h_lo_m);
  // Re-encoding gives the same bytes.
  std::vector<unsigned char> again(back.getEncodedSize());
  back.encode(again.data(), 0, static_cast<int>(again.size()));
  EXPECT_EQ(again, buf);
  EXPECT_TRUE(same_profile(back, m));
  atmosphere_model_t other = back;
  other.frame = 8;  // frames differ, the profile is the same
  EXPECT_TRUE(same_profile(other, m));
  other.coefficients[3] *= 1 + 1e-15;
  EXPECT_FALSE(same_profile(other, m));
  // The rebuilt profile is the sent one, evaluated anywhere.
  const atmosphere::Profile q = from_message(back);
  ASSERT_EQ(q.num_sections(), p.num_sections());
  for (double h = -2e3; h < 600e3; h += 777.7) {
    double t1, r1, t2, r2;
    p.eval(h, t1, r1);
    q.eval(h, t2, r2);
    EXPECT_EQ(t1, t2) << h;
    EXPECT_EQ(r1, r2) << h;
  }
}

TEST(AtmosphereMessage, RejectsMalformedContents) {
  atmosphere_model_t m{};
  EXPECT_THROW(from_message(m), std::invalid_argument);  // no sections
  const auto cols = atmosphere::read_table(std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt");
  const atmosphere::Grid grid(cols, atmosphere::GridOptions{}, "shipped");
  m = to_message(*grid.at(0, 0).profile);
  m.coefficients.resize(3);
  m.n_coefficients = 3;
  EXPECT_THROW(from_message(m), std::invalid_argument);  // too few coefficients
  std::vector<unsigned char> buf(m.getEncodedSize());
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  atmosphere_model_t back;
  EXPECT_LT(back.decode(buf.data(), 0, static_cast<int>(buf.size()) / 2), 0);  // truncated
  buf[0] ^= 0xff;
  EXPECT_LT(back.decode(buf.data(), 0, static_cast<int>(buf.size())), 0);  // fingerprint
}

// usable() says, without building the profile, what from_message accepts:
// a shipped fit and no sections (vacuum) yes; sections that do not meet,
// a degree past any fit's, too few coefficients no.
TEST(AtmosphereMessage, UsableIsWhatFromMessageAccepts) {
  const auto cols = atmosphere::read_table(std::string(MARSIM_SOURCE_DIR) + "/data/mars-gram/MarsGRAMNominal.txt");
  const atmosphere::Grid grid(cols, atmosphere::GridOptions{}, "shipped");
  const atmosphere_model_t good = to_message(*grid.at(0, 0).profile);
  ASSERT_GE(good.n_sections, 2);
  EXPECT_TRUE(usable(good));
  EXPECT_NO_THROW(from_message(good));
  EXPECT_TRUE(usable(atmosphere_model_t{}));
  atmosphere_model_t gap = good;
  gap.h_lo_m[1] += 1.0;
  atmosphere_model_t degree = good;
  degree.t_degree[0] = atmosphere::kMaxDegree + 1;
  atmosphere_model_t few = good;
  few.coefficients.resize(3);
  few.n_coefficients = 3;
  for (const atmosphere_model_t* m : {&gap, &degree, &few}) {
    EXPECT_FALSE(usable(*m));
    EXPECT_THROW(from_message(*m), std::invalid_argument);
  }
}

}  // namespace
}  // namespace marsim::net
