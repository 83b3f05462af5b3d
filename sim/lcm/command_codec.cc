#include "sim/lcm/command_codec.h"

namespace marsim::net {

guidance_command_t to_message(std::int64_t run_id, std::int64_t frame, double t_s, const FrameCommand& c) {
  guidance_command_t m{};
  m.run_id = run_id;
  m.frame = frame;
  m.t_s = t_s;
  m.engine_on = c.thrust.engine_on;
  m.cutoff_t_s = c.cutoff_t_s;
  m.throttle = c.thrust.throttle;
  m.mode = c.thrust.mode == ThrustMode::kAttitude ? guidance_command_t::MODE_ATTITUDE
                                                  : guidance_command_t::MODE_GIMBAL;
  m.eps_rad = c.thrust.eps_rad;
  m.psi_rad = c.thrust.psi_rad;
  m.pitch_rad = c.thrust.pitch_rad;
  m.azimuth_rad = c.thrust.azimuth_rad;
  m.target_unreachable = c.target_unreachable;
  return m;
}

FrameCommand from_message(const guidance_command_t& m) {
  FrameCommand f;
  f.thrust.engine_on = m.engine_on;
  f.thrust.throttle = m.throttle;
  f.thrust.mode = m.mode == guidance_command_t::MODE_ATTITUDE ? ThrustMode::kAttitude : ThrustMode::kGimbal;
  f.thrust.eps_rad = m.eps_rad;
  f.thrust.psi_rad = m.psi_rad;
  f.thrust.pitch_rad = m.pitch_rad;
  f.thrust.azimuth_rad = m.azimuth_rad;
  f.cutoff_t_s = m.cutoff_t_s;
  f.target_unreachable = m.target_unreachable;
  return f;
}

}  // namespace marsim::net
