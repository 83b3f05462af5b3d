// marsim-guidance: the guidance computer of a distributed run. Each frame it
// reads the state from the tick and answers with the command for the frame
// (fixed mode: the scenario's constant angles until the burn time).
// --replay: fed by lcm-logplayer, it publishes on MARSIM_COMMAND_REPLAY
// what it would have commanded, for comparison with the logged commands.
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

#include "sim/lcm/command_codec.h"
#include "lockstep/node.h"
#include "lockstep/process_options.h"
#include "lockstep/participant.h"
#include "marsim/guidance_command_t.hpp"
#include "guidance/guidance.h"
#include "sim/flight/sequencer.h"
#include "sim/scenario/scenario.h"

namespace po = boost::program_options;
using namespace marsim;

int main(int argc, char** argv) {
  net::ProcessOptions o;
  o.seed = 2;
  po::options_description extra("guidance");
  extra.add_options()("replay", "answer replayed ticks on MARSIM_COMMAND_REPLAY, take any run id");
  if (int rc = net::parse_process_options(argc, argv, "marsim-guidance", extra, true, o); rc >= 0) return rc;
  Scenario sc;
  try {
    sc = load_scenario(o.scenario, o.sets);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-guidance: %s\n", e.what());
    return 2;
  }
  const double timeout = o.timeout_s;
  std::unique_ptr<guidance::Guidance> gd;
  try {
    gd = std::make_unique<guidance::Guidance>(sc);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-guidance: %s\n", e.what());
    return 2;
  }
  std::string failure;
  const auto& vm = o.vm;
  try {
    net::Node node(o.node("guidance"));
    const bool replay = vm.count("replay") > 0;
    std::map<std::int64_t, guidance_command_t> sent;
    auto answer = [&](const frame_tick_t& t, bool fresh) {
      const char* channel = replay ? "MARSIM_COMMAND_REPLAY" : net::kCommand;
      // A resent tick: the logger may also lack the previous frame's answer.
      if (!fresh && !replay) {
        auto prev = sent.find(t.frame - 1);
        if (prev != sent.end()) node.publish(channel, prev->second);
      }
      if (t.final) return;
      auto it = sent.find(t.frame);
      if (it == sent.end()) {
        const State x{t.state.r_I[0], t.state.r_I[1], t.state.r_I[2], t.state.v_I[0],
                      t.state.v_I[1], t.state.v_I[2], t.state.mass_kg};
        const FrameCommand c = gd->command(t.t_s, t.period_s, x);
        if (!gd->failure().empty()) failure = gd->failure();
        it = sent.emplace(t.frame, net::to_message(t.run_id, t.frame, t.t_s, c)).first;
        if (sent.size() > 64) sent.erase(sent.begin());
      }
      node.publish(channel, it->second);
    };
    if (replay) {
      // No handshake: follow the log until its final tick (or silence).
      bool done = false;
      double last = net::now_s();
      node.subscribe<frame_tick_t>(net::kTick, [&](const frame_tick_t& t, const lcm::ReceiveBuffer&) {
        last = net::now_s();
        if (t.frame >= 0) answer(t, true);
        if (t.final) done = true;
      }, false);
      while (!done && net::now_s() - last < timeout) node.wait_until(net::now_s() + 0.1, [&] { return done; });
      return done ? 0 : 3;
    }
    net::ParticipantOptions po_;
    po_.timeout_s = timeout;
    return net::run_participant(node, po_, answer, [] { return true; }, [&] { return failure; });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-guidance: %s\n", e.what());
    return 1;
  }
}
