// marsim-guidance: the guidance computer of a distributed run. Each frame it
// reads the state from the tick and answers with the command for the frame
// (fixed mode: the scenario's constant angles until the burn time). A
// target out of reach goes to the integrator in the command
// (target_unreachable), which ends the flight as marsim-solo does.
// --replay: fed by lcm-logplayer, it publishes on MARSIM_COMMAND_REPLAY
// what it would have commanded, for comparison with the logged commands.
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>
#include <memory>

#include "exit_codes.h"
#include "marsim/version.h"
#include "sim/lcm/command_codec.h"
#include "lockstep/udpm_node.h"
#include "lockstep/process_options.h"
#include "lockstep/participant.h"
#include "marsim/guidance_command_t.hpp"
#include "guidance/guidance.h"
#include "sim/flight/sequencer.h"
#include "sim/scenario/scenario.h"

namespace po = boost::program_options;
using namespace marsim;

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-guidance")) return 0;
  lockstep::ProcessOptions o;
  o.seed = 2;
  po::options_description extra("guidance");
  extra.add_options()("version", "print the version")(
      "replay", "answer replayed ticks on MARSIM_COMMAND_REPLAY, take any run id");
  if (int rc = lockstep::parse_process_options(argc, argv, "marsim-guidance", extra, true, o); rc >= 0) return rc;
  Scenario sc;
  try {
    sc = load_scenario(o.scenario, o.sets);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-guidance: %s\n", e.what());
    return exit_code::kBadInput;
  }
  const double timeout = o.timeout_s;
  std::unique_ptr<guidance::Guidance> gd;
  try {
    gd = std::make_unique<guidance::Guidance>(sc);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-guidance: %s\n", e.what());
    return exit_code::kBadInput;
  }
  const auto& vm = o.vm;
  try {
    lockstep::UdpmNode node(o.node("guidance"));
    const bool replay = vm.count("replay") > 0;
    lockstep::AnswerCache<guidance_command_t> sent;
    const std::string channel = replay ? "MARSIM_COMMAND_REPLAY" : lockstep::kCommand;
    auto answer = [&](const frame_tick_t& t, bool fresh) {
      lockstep::answer_tick<guidance_command_t>(node, channel, sent, t, fresh, [&] {
        const State x{t.state.r_I[0], t.state.r_I[1], t.state.r_I[2], t.state.v_I[0],
                      t.state.v_I[1], t.state.v_I[2], t.state.mass_kg};
        return net::to_message(t.run_id, t.frame, t.t_s, gd->command(t.t_s, t.period_s, x));
      }, !replay);
    };
    if (replay) {
      // No handshake: follow the log until its final tick (or silence).
      bool done = false;
      double last = lockstep::now_s();
      node.subscribe<frame_tick_t>(lockstep::kTick, [&](const frame_tick_t& t, const lcm::ReceiveBuffer&) {
        last = lockstep::now_s();
        if (t.frame >= 0) answer(t, true);
        if (t.is_final) done = true;
      }, false);
      while (!done && lockstep::now_s() - last < timeout) node.wait_until(lockstep::now_s() + 0.1, [&] { return done; });
      if (done) return exit_code::kOk;
      std::fprintf(stderr, "marsim-guidance: no tick for %g s before the replay's final tick\n", timeout);
      return exit_code::kLostParticipant;
    }
    return lockstep::run_participant(node, o.participant(), answer);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-guidance: %s\n", e.what());
    return exit_code::kFailure;
  }
}
