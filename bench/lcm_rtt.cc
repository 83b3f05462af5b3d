// marsim-lcm-rtt: LCM round-trip time on the current URL.
//   marsim-lcm-rtt pong          echoes MARSIM_PING on MARSIM_PONG
//   marsim-lcm-rtt ping N        sends N pings, prints the median round trip [us]
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "lockstep/udpm_node.h"
#include "marsim/version.h"
#include "marsim/frame_ack_t.hpp"

using namespace marsim;

namespace {

constexpr const char* kUsage =
    "usage: marsim-lcm-rtt pong       echoes MARSIM_PING on MARSIM_PONG (until a ping of frame -1)\n"
    "       marsim-lcm-rtt ping [N]   sends N pings (default 1000), prints the median round trip [us]\n"
    "  on LCM's default URL (LCM_DEFAULT_URL); --help, --version\n";

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-lcm-rtt")) return 0;
  if (answer_help(argc, argv, kUsage)) return 0;
  if (argc < 2 || (std::strcmp(argv[1], "ping") != 0 && std::strcmp(argv[1], "pong") != 0)) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string mode = argv[1];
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
  const int n = argc > 2 ? std::atoi(argv[2]) : 1000;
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
