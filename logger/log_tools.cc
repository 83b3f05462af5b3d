#include "logger/log_tools.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "lockstep/udpm_node.h"
#include "logger/log_scan.h"
#include "marsim/atmosphere_model_t.hpp"
#include "marsim/event_t.hpp"
#include "marsim/frame_tick_t.hpp"
#include "marsim/guidance_command_t.hpp"
#include "marsim/run_summary_t.hpp"
#include "marsim/taylor_step_t.hpp"
#include "sim/text/number_text.h"

namespace marsim::logger {
namespace {

// The log's events, or nothing (and a message) when the file cannot be read.
// A log that breaks off (cut, spliced, corrupt) gives its events up to the
// break, and the break is reported on stderr.
bool read_log(const std::string& path, LogScan& scan) {
  try {
    scan = scan_log(path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-log: %s\n", e.what());
    return false;
  }
  if (!scan.problem.empty()) std::fprintf(stderr, "marsim-log: %s: %s\n", path.c_str(), scan.problem.c_str());
  return true;
}

}  // namespace

// Per step: start, size, order and, for every order k, the largest
// |c_ik| h^k over the state (relative to the variable's size): how fast the
// series falls off; and the polynomials' kind (taylor, hermite5, hermite3).
int taylor_sizes(const std::string& path) {
  LogScan scan;
  if (!read_log(path, scan)) return 2;
  std::printf("t0_s,h_s,order,k,term,kind\n");
  long malformed = 0;
  for (const ScannedEvent& e : scan.events) {
    if (e.channel != lockstep::kTaylor) continue;
    taylor_step_t s;
    if (!decode_logged(e, s) || !step_consistent(s)) {
      ++malformed;
      continue;
    }
    const int p1 = s.order + 1;
    for (int k = 0; k <= s.order; ++k) {
      double m = 0;
      for (int v = 0; v < s.n_vars; ++v) {
        const double scale = std::max(1.0, std::abs(s.coefficients[v * p1]));
        m = std::max(m, std::abs(s.coefficients[v * p1 + k]) * std::pow(s.h_s, k) / scale);
      }
      std::printf("%s,%s,%d,%d,%s,%s\n", significant_text(s.t0_s, 9).c_str(), significant_text(s.h_s, 9).c_str(),
                  s.order, k, significant_text(m, 6, std::chars_format::scientific).c_str(), s.kind.c_str());
    }
  }
  if (malformed > 0)
    std::fprintf(stderr, "marsim-log: %s: malformed: %ld Taylor steps do not decode\n", path.c_str(), malformed);
  if (scan.events.empty() && scan.problem.empty()) std::fprintf(stderr, "marsim-log: %s: empty: no event\n", path.c_str());
  return scan.problem.empty() && malformed == 0 && !scan.events.empty() ? 0 : 1;
}

int compare_replay(const std::string& path, const std::string& url, double timeout) {
  std::map<std::int64_t, std::vector<unsigned char>> logged;
  {
    LogScan scan;
    if (!read_log(path, scan)) return 2;
    for (const ScannedEvent& e : scan.events) {
      if (e.channel != lockstep::kCommand) continue;
      guidance_command_t c;
      if (!decode_logged(e, c)) continue;
      // The message's own bytes: a keyed run's log has its MAC after them.
      logged[c.frame] = std::vector<unsigned char>(e.data.begin(), e.data.begin() + c.getEncodedSize());
    }
  }
  lockstep::UdpmNode node({"compare", 0, url, 0.0, 1, std::nullopt});
  long same = 0, differ = 0;
  bool final_seen = false;
  double last = lockstep::now_s();
  node.subscribe<guidance_command_t>("MARSIM_COMMAND_REPLAY", [&](const guidance_command_t& c, const lcm::ReceiveBuffer& rb) {
    last = lockstep::now_s();
    auto it = logged.find(c.frame);
    if (it == logged.end()) { ++differ; return; }
    // The message's bytes (a replaying guidance with a key appends a MAC,
    // over its own channel).
    const auto n = static_cast<size_t>(c.getEncodedSize());
    const bool eq = it->second.size() == n && std::memcmp(it->second.data(), rb.data, n) == 0;
    (eq ? same : differ)++;
    if (!eq) std::fprintf(stderr, "frame %lld: replayed command differs from the logged one\n", static_cast<long long>(c.frame));
  }, false);
  node.subscribe<frame_tick_t>(lockstep::kTick, [&](const frame_tick_t& t, const lcm::ReceiveBuffer&) {
    last = lockstep::now_s();
    if (t.is_final) final_seen = true;
  }, false);
  while (!final_seen && lockstep::now_s() - last < timeout) node.wait_until(lockstep::now_s() + 0.1, [&] { return final_seen; });
  node.wait_until(lockstep::now_s() + 0.3, [] { return false; });
  std::printf("replayed commands: %ld identical, %ld different, of %zu logged\n", same, differ, logged.size());
  return differ == 0 && same > 0 ? 0 : 1;
}

}  // namespace marsim::logger
