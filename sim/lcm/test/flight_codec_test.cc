// The flight's messages survive the wire: a command, a Taylor step and an
// event go to their LCM message, through its encoded bytes and back, with
// every field bit for bit.
#include <gtest/gtest.h>

#include <vector>

#include "sim/lcm/command_codec.h"
#include "sim/lcm/flight_messages.h"
#include "sim/model/lcm/telemetry_codec.h"

namespace marsim::net {
namespace {

// Encodes m and decodes a fresh copy from the bytes.
template <class Msg>
Msg through_bytes(const Msg& m) {
  std::vector<unsigned char> b(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(b.data(), 0, static_cast<int>(b.size())), static_cast<int>(b.size()));
  Msg out;
  EXPECT_EQ(out.decode(b.data(), 0, static_cast<int>(b.size())), static_cast<int>(b.size()));
  return out;
}

TEST(CommandCodec, RoundTripsEveryField) {
  for (const ThrustMode mode : {ThrustMode::kGimbal, ThrustMode::kAttitude}) {
    FrameCommand c;
    c.thrust.engine_on = true;
    c.thrust.throttle = 0.8125;
    c.thrust.mode = mode;
    c.thrust.eps_rad = -0.0116;
    c.thrust.psi_rad = 0.1 / 3;
    c.thrust.pitch_rad = 1.2345678901234567;
    c.thrust.azimuth_rad = -2.5;
    c.cutoff_t_s = 141.99999999999997;
    if (mode == ThrustMode::kAttitude) c.target_unreachable = "the target is out of reach (t = 84 s)";
    const guidance_command_t m = through_bytes(to_message(7, 42, 84.0, c));
    EXPECT_EQ(m.run_id, 7);
    EXPECT_EQ(m.frame, 42);
    EXPECT_EQ(m.t_s, 84.0);
    const FrameCommand back = from_message(m);
    EXPECT_EQ(back.thrust.engine_on, c.thrust.engine_on);
    EXPECT_EQ(back.thrust.throttle, c.thrust.throttle);
    EXPECT_EQ(back.thrust.mode, c.thrust.mode);
    EXPECT_EQ(back.thrust.eps_rad, c.thrust.eps_rad);
    EXPECT_EQ(back.thrust.psi_rad, c.thrust.psi_rad);
    EXPECT_EQ(back.thrust.pitch_rad, c.thrust.pitch_rad);
    EXPECT_EQ(back.thrust.azimuth_rad, c.thrust.azimuth_rad);
    EXPECT_EQ(back.cutoff_t_s, c.cutoff_t_s);
    EXPECT_EQ(back.target_unreachable, c.target_unreachable);
  }
}

TEST(FlightMessages, TaylorStepRoundTripsItsCoefficients) {
  TaylorStepRecord s;
  s.t0_s = 12.375;
  s.h_s = 0.1 / 7;
  s.order = 3;
  s.kind = "hermite3";
  for (int i = 0; i < kStateSize * (s.order + 1); ++i) s.coefficients.push_back(1.0 / (i + 3) - 0.25);
  const TaylorStepRecord back = from_message(through_bytes(to_message(s)));
  EXPECT_EQ(back.kind, "hermite3");
  EXPECT_EQ(back.t0_s, s.t0_s);
  EXPECT_EQ(back.h_s, s.h_s);
  EXPECT_EQ(back.order, s.order);
  EXPECT_EQ(back.coefficients, s.coefficients);
}

TEST(FlightMessages, EventRoundTripsKindDetailAndState) {
  FlightEvent e;
  e.t_s = 142.5;
  e.kind = "burnout";
  e.detail = "m = 308.2 kg";
  e.x = {3.4e6, -1.0 / 3, 2e5, 3500.25, -0.5, 1e-300, 308.2};
  const FlightEvent back = from_message(through_bytes(to_message(e)));
  EXPECT_EQ(back.t_s, e.t_s);
  EXPECT_EQ(back.kind, e.kind);
  EXPECT_EQ(back.detail, e.detail);
  EXPECT_EQ(back.x, e.x);
}

}  // namespace
}  // namespace marsim::net
