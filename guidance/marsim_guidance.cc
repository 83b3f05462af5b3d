// marsim-guidance: the guidance computer of a distributed run. Each frame it
// reads the state from the tick and answers with the command for the frame
// (fixed mode: the scenario's constant angles until the burn time).
// --replay: fed by lcm-logplayer, it publishes on MARSIM_COMMAND_REPLAY
// what it would have commanded, for comparison with the logged commands.
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>
#include <map>

#include "lcmtypes/node.h"
#include "lcmtypes/participant.h"
#include "marsim/guidance_command_t.hpp"
#include "sim/framed.h"
#include "sim/scenario.h"

namespace po = boost::program_options;
using namespace marsim;

namespace {

guidance_command_t to_message(std::int64_t run_id, std::int64_t frame, double t, const FrameCommand& c) {
  guidance_command_t m{};
  m.run_id = run_id;
  m.frame = frame;
  m.t_s = t;
  m.engine_on = c.thrust.engine_on;
  m.cutoff_t_s = c.cutoff_t_s;
  m.throttle = c.thrust.throttle;
  m.mode = c.thrust.mode == ThrustMode::kAttitude ? guidance_command_t::MODE_ATTITUDE
                                                  : guidance_command_t::MODE_GIMBAL;
  m.eps_rad = c.thrust.eps_rad;
  m.psi_rad = c.thrust.psi_rad;
  m.pitch_rad = c.thrust.pitch_rad;
  m.azimuth_rad = c.thrust.azimuth_rad;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, url;
  std::vector<std::string> sets;
  std::int64_t run_id = 1;
  double timeout = 5.0, drop = 0.0;
  std::uint64_t seed = 2;
  po::options_description opts("marsim-guidance SCENARIO [options]");
  opts.add_options()("help,h", "this help")("scenario", po::value(&scenario_path), "scenario file")(
      "set", po::value(&sets)->composing(), "override a key: section.key=value")(
      "run-id", po::value(&run_id), "run identifier")("lcm-url", po::value(&url), "LCM URL")(
      "timeout", po::value(&timeout), "give up when the integrator is silent this long [s]")(
      "replay", "answer replayed ticks on MARSIM_COMMAND_REPLAY, take any run id")(
      "drop-rate", po::value(&drop), "test only: drop this fraction of received messages")(
      "seed", po::value(&seed), "seed of the drop-rate generator");
  po::positional_options_description pos;
  pos.add("scenario", 1);
  po::variables_map vm;
  Scenario sc;
  try {
    po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
    po::notify(vm);
    if (vm.count("help") || scenario_path.empty()) {
      std::cout << opts << "\n";
      return vm.count("help") ? 0 : 2;
    }
    sc = load_scenario(scenario_path, sets);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-guidance: %s\n", e.what());
    return 2;
  }
  try {
    net::Node node({"guidance", run_id, url, drop, seed});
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
        const FrameCommand c = fixed_guidance(sc, t.t_s, t.period_s);
        it = sent.emplace(t.frame, to_message(t.run_id, t.frame, t.t_s, c)).first;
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
    return net::run_participant(node, po_, answer);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-guidance: %s\n", e.what());
    return 1;
  }
}
