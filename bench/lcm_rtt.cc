// marsim-lcm-rtt: LCM round-trip time on the current URL.
//   marsim-lcm-rtt pong          echoes MARSIM_PING on MARSIM_PONG
//   marsim-lcm-rtt ping N        sends N pings, prints the median round trip [us]
#include <lcm/lcm-cpp.hpp>

#include <boost/program_options.hpp>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/options/tool_options.h"
#include "lockstep/udpm_node.h"
#include "marsim/version.h"
#include "marsim/frame_ack_t.hpp"

using namespace marsim;

namespace {

constexpr const char* kUsage =
    "usage: marsim-lcm-rtt pong       echoes MARSIM_PING on MARSIM_PONG (until a ping of frame -1)\n"
    "       marsim-lcm-rtt ping [N]   sends N pings (default 1000), prints the median round trip [us]\n"
    "  on LCM's default URL (LCM_DEFAULT_URL); --help, --version\n";

// MODE [N] through Boost.Program_options (apps/options: positional only,
// any option is unknown); false (said) on anything else.
bool parse_args(int argc, char** argv, std::string& mode, int& n) {
  namespace po = boost::program_options;
  std::vector<std::string> args;
  po::options_description opts;
  opts.add_options()("args", po::value(&args));
  po::positional_options_description pos;
  pos.add("args", -1);
  po::variables_map vm;
  if (tools::parse_tool_options(argc, argv, 1, "marsim-lcm-rtt", opts, pos, vm) >= 0) return false;
  if (args.empty() || (args[0] != "ping" && args[0] != "pong")) {
    std::fprintf(stderr, "marsim-lcm-rtt: %s%s\n%s", args.empty() ? "no mode" : "unknown mode ",
                 args.empty() ? "" : args[0].c_str(), kUsage);
    return false;
  }
  const size_t most = args[0] == "ping" ? 2 : 1;
  if (args.size() > most) {
    std::fprintf(stderr, "marsim-lcm-rtt: unexpected argument %s\n%s", args[most].c_str(), kUsage);
    return false;
  }
  mode = args[0];
  if (args.size() == 2) {
    const std::string& t = args[1];
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
    if (ec != std::errc() || end != t.data() + t.size() || n < 1) {
      std::fprintf(stderr, "marsim-lcm-rtt: ping N: '%s' is not a whole number >= 1\n", t.c_str());
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-lcm-rtt")) return 0;
  if (answer_help(argc, argv, kUsage)) return 0;
  std::string mode;
  int n = 1000;
  if (!parse_args(argc, argv, mode, n)) return 2;
  lockstep::UdpmNode node({mode, 0, "", 0.0, 1, std::nullopt});
  if (mode == "pong") {
    bool quit = false;
    node.subscribe<frame_ack_t>("MARSIM_PING", [&](const frame_ack_t& m, const lcm::ReceiveBuffer&) {
      if (m.frame < 0) quit = true;
      node.publish("MARSIM_PONG", m);
    }, false);
    while (!quit) node.wait_until(lockstep::now_s() + 1.0, [&] { return quit; });
    return 0;
  }
  std::int64_t got = -1;
  node.subscribe<frame_ack_t>("MARSIM_PONG", [&](const frame_ack_t& m, const lcm::ReceiveBuffer&) { got = m.frame; }, false);
  std::vector<double> rtt;
  frame_ack_t m{};
  m.participant = "ping";
  for (int i = 0; i < n + 50; ++i) {
    m.frame = i;
    const double t0 = lockstep::now_s();
    node.publish("MARSIM_PING", m);
    if (!node.wait_until(t0 + 0.5, [&] { return got == i; })) continue;
    if (i >= 50) rtt.push_back((lockstep::now_s() - t0) * 1e6);  // after warm-up
  }
  m.frame = -1;
  for (int i = 0; i < 3; ++i) node.publish("MARSIM_PING", m);
  std::sort(rtt.begin(), rtt.end());
  if (rtt.empty()) { std::printf("lcm_round_trip_us: none answered\n"); return 1; }
  std::printf("lcm_round_trip_us: %.1f (median of %zu; 90%% under %.1f)\n", rtt[rtt.size() / 2], rtt.size(),
              rtt[rtt.size() * 9 / 10]);
  return 0;
}
