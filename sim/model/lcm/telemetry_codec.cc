#include "sim/model/lcm/telemetry_codec.h"

namespace marsim::net {

taylor_step_t to_message(const TaylorStepRecord& step) {
  taylor_step_t m{};
  m.t0_s = step.t0_s;
  m.h_s = step.h_s;
  m.order = step.order;
  m.n_vars = kStateSize;
  m.coefficients = step.coefficients;
  m.n_coefficients = static_cast<int32_t>(m.coefficients.size());
  m.kind = step.kind;
  return m;
}

event_t to_message(const FlightEvent& e) {
  event_t m{};
  m.t_s = e.t_s;
  m.kind = e.kind;
  m.detail = e.detail;
  for (int i = 0; i < 3; ++i) {
    m.r_I[i] = e.x[i];
    m.v_I[i] = e.x[i + 3];
  }
  m.mass_kg = e.x[6];
  return m;
}

TaylorStepRecord from_message(const taylor_step_t& m) {
  TaylorStepRecord s;
  s.t0_s = m.t0_s;
  s.h_s = m.h_s;
  s.order = m.order;
  s.coefficients = m.coefficients;
  s.kind = m.kind;
  return s;
}

FlightEvent from_message(const event_t& m) {
  FlightEvent e;
  e.t_s = m.t_s;
  e.kind = m.kind;
  e.detail = m.detail;
  for (int i = 0; i < 3; ++i) {
    e.x[i] = m.r_I[i];
    e.x[3 + i] = m.v_I[i];
  }
  e.x[6] = m.mass_kg;
  return e;
}

}  // namespace marsim::net
