// The guidance command of a frame as an LCM message and back.
#pragma once

#include "marsim/guidance_command_t.hpp"
#include "sim/flight/sequencer.h"

namespace marsim::net {

guidance_command_t to_message(std::int64_t run_id, std::int64_t frame, double t_s, const FrameCommand& c);
FrameCommand from_message(const guidance_command_t& m);

}  // namespace marsim::net
