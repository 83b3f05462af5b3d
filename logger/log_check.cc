// marsim-log check: is this log one whole run? (logger/log_tools.h)
// The log's structure (logger/log_scan.h), then what belongs to the run:
// the record's channels (tick, command, atmosphere, Taylor steps, events,
// summary), keyed by frame (and index). A message seen twice with the same
// bytes is a resend (an lcm-logger capture holds every one); two different
// messages for one key, or two run ids, make a mixed log. Other channels
// (acknowledgements, the start-up handshake) are counted, not judged.
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "lockstep/auth.h"
#include "lockstep/node.h"
#include "logger/log_scan.h"
#include "logger/log_tools.h"
#include "marsim/abort_t.hpp"
#include "marsim/atmosphere_model_t.hpp"
#include "marsim/event_t.hpp"
#include "marsim/frame_tick_t.hpp"
#include "marsim/guidance_command_t.hpp"
#include "marsim/run_summary_t.hpp"
#include "marsim/taylor_step_t.hpp"

namespace marsim::logger {
namespace {

constexpr double kDenseTolerance = 1e-12;  // relative; the chained polynomials of one run

double poly(const double* c, int order, double tau) {
  double s = c[order];
  for (int k = order - 1; k >= 0; --k) s = s * tau + c[k];
  return s;
}

// The run's messages by key; resends counted, conflicts reported.
struct Record {
  std::map<std::tuple<std::int64_t, std::string, std::int64_t, int>, std::vector<unsigned char>> seen;
  std::set<std::int64_t> run_ids;
  long resends = 0, malformed = 0;
  std::vector<std::string> problems;
  // true: first time this key is seen (the message is kept).
  bool add(const ScannedEvent& e, std::int64_t run_id, std::int64_t frame, int index) {
    run_ids.insert(run_id);
    auto [it, fresh] = seen.emplace(std::make_tuple(run_id, e.channel, frame, index), e.data);
    if (fresh) return true;
    if (it->second == e.data) {
      ++resends;
    } else if (problems.size() < 5) {
      problems.push_back("mixed: two different " + e.channel + " messages for frame " + std::to_string(frame) +
                         (index >= 0 ? " index " + std::to_string(index) : "") + " (event " +
                         std::to_string(e.eventnum) + ")");
    }
    return false;
  }
};

// The log's record, decoded: each key's first message, and the problems.
struct Messages {
  std::map<std::string, long> per_channel;
  std::map<std::int64_t, frame_tick_t> ticks;
  std::map<std::int64_t, std::map<int, taylor_step_t>> steps;
  std::map<std::int64_t, int> commands, atmospheres, events;
  long summaries = 0, other = 0;
  Record rec;
  std::vector<std::string> aborts;
};

// One event into m; false when its message does not decode.
bool add_event(const ScannedEvent& e, Messages& m) {
  Record& rec = m.rec;
  if (e.channel == lockstep::kTick) {
    frame_tick_t t;
    if (!decode_logged(e, t)) return false;
    if (t.frame >= 0 && rec.add(e, t.run_id, t.frame, -1)) m.ticks[t.frame] = t;  // < 0: a capture's handshake
  } else if (e.channel == lockstep::kTaylor) {
    taylor_step_t s;
    if (!decode_logged(e, s) || !step_consistent(s)) return false;
    if (rec.add(e, s.run_id, s.frame, s.index)) m.steps[s.frame][s.index] = s;
  } else if (e.channel == lockstep::kCommand) {
    guidance_command_t c;
    if (!decode_logged(e, c)) return false;
    if (rec.add(e, c.run_id, c.frame, -1)) ++m.commands[c.frame];
  } else if (e.channel == lockstep::kAtmosphere) {
    atmosphere_model_t a;
    if (!decode_logged(e, a)) return false;
    if (rec.add(e, a.run_id, a.frame, -1)) ++m.atmospheres[a.frame];
  } else if (e.channel == lockstep::kEvent) {
    event_t v;
    if (!decode_logged(e, v)) return false;
    if (rec.add(e, v.run_id, v.frame, v.index)) ++m.events[v.frame];
  } else if (e.channel == lockstep::kSummary) {
    run_summary_t s;
    if (!decode_logged(e, s)) return false;
    if (rec.add(e, s.run_id, -1, -1)) ++m.summaries;
  } else if (e.channel == lockstep::kAbort) {
    abort_t a;
    if (!decode_logged(e, a)) return false;
    rec.run_ids.insert(a.run_id);
    if (m.aborts.size() < 8) m.aborts.push_back("aborted: " + a.participant + ": " + a.reason);
  } else {
    ++m.other;  // not part of the record (acknowledgements, another tool's channel)
  }
  return true;
}

template <class Map>
auto value_or(const Map& map, std::int64_t key, typename Map::mapped_type none) {
  const auto it = map.find(key);
  return it == map.end() ? none : it->second;
}

// Every frame there, each whole: its command and atmosphere, and as many
// Taylor steps and events as the next tick says. Only the frames logged
// are visited: a tick's frame number is a claim, and counting up to a
// claimed 2^62 took the check's memory and time without bound.
void check_frames(const Messages& m, std::vector<std::string>& problems) {
  const std::int64_t last = m.ticks.empty() ? -1 : m.ticks.rbegin()->first;
  const std::int64_t missing = last + 1 - static_cast<std::int64_t>(m.ticks.size());
  long incomplete = 0;
  std::int64_t first_bad = -1;
  for (const auto& [k, tick] : m.ticks) {
    if (k == last) break;
    const auto next = m.ticks.find(k + 1);
    const std::int64_t n_steps = next == m.ticks.end() ? -1 : next->second.prev_telemetry_count;
    const auto by_index = m.steps.find(k);
    const std::int64_t n_have = by_index == m.steps.end() ? 0 : static_cast<std::int64_t>(by_index->second.size());
    // Its steps are indices 0..count-1 (a map's keys are distinct and sorted).
    const bool steps_whole =
        n_have == n_steps && (n_have == 0 || (by_index->second.begin()->first == 0 &&
                                              by_index->second.rbegin()->first == n_steps - 1));
    const bool whole = m.commands.count(k) && m.atmospheres.count(k) && next != m.ticks.end() && steps_whole &&
                       value_or(m.events, k, 0) == next->second.prev_event_count;
    if (!whole) {
      ++incomplete;
      if (first_bad < 0) first_bad = k;
    }
  }
  if (m.ticks.empty()) problems.push_back("empty: no frame of a run");
  // (A capture by lcm-logger holds only what reached it: udpm loses packets
  // a busy receiver does not read in time, which the run itself resends.)
  if (missing > 0)
    problems.push_back("incomplete: " + std::to_string(missing) + " frames missing of 0.." + std::to_string(last) +
                       " (never written, or lost on the way to a capture)");
  if (incomplete > 0)
    problems.push_back("incomplete: " + std::to_string(incomplete) + " frames lack a message (first: frame " +
                       std::to_string(first_bad) + ")");
  const bool final_seen = !m.ticks.empty() && m.ticks.rbegin()->second.is_final;
  if (!m.ticks.empty() && (!final_seen || m.summaries == 0))
    problems.push_back(std::string("truncated: ") + (final_seen ? "no summary" : "no final frame") +
                       " after frame " + std::to_string(last) + " (the run did not finish, or the log is cut)");
}

// Dense output: each step's polynomial at its end is where the next step
// starts: step index+1 of the frame, or for the frame's last step (as the
// next tick counts them) the next tick's state. A step whose successor is
// not in the log (a capture's lost packet), or is beyond the frame's count,
// has nothing to chain to; the frame is already reported incomplete.
// Returns the largest relative mismatch; `checked` counts the steps chained.
double dense_mismatch(const Messages& m, long& checked) {
  double worst = 0;
  for (const auto& [k, by_index] : m.steps) {
    const auto tick_after = m.ticks.find(k + 1);
    const std::int64_t count = tick_after == m.ticks.end() ? -1 : tick_after->second.prev_telemetry_count;
    for (auto it = by_index.begin(); it != by_index.end(); ++it) {
      const taylor_step_t& s = it->second;
      const std::int64_t p1 = s.order + std::int64_t{1}, following = s.index + std::int64_t{1};
      std::vector<double> next_state;
      const auto nx = std::next(it);
      if (nx != by_index.end() && nx->first == following && (count < 0 || following < count)) {
        const taylor_step_t& n = nx->second;
        if (n.n_vars != s.n_vars) continue;
        for (std::int64_t v = 0; v < s.n_vars; ++v) next_state.push_back(n.coefficients[v * (n.order + std::int64_t{1})]);
      } else if (following == count && s.n_vars == 7) {
        const auto& st = tick_after->second.state;
        next_state = {st.r_I[0], st.r_I[1], st.r_I[2], st.v_I[0], st.v_I[1], st.v_I[2], st.mass_kg};
      } else {
        continue;
      }
      for (std::int64_t v = 0; v < s.n_vars; ++v) {
        const double end = poly(&s.coefficients[v * p1], s.order, s.h_s);
        worst = std::max(worst, std::abs(end - next_state[v]) / std::max(1.0, std::abs(next_state[v])));
      }
      ++checked;
    }
  }
  return worst;
}

// The events that carry no valid MAC under the key: how many, and the first.
struct Unauthenticated {
  long count = 0;
  std::string first;  // "event N (CHANNEL)"
  bool authentic(const lockstep::Key& key, const ScannedEvent& e) {
    const std::size_t n = e.data.size();
    const std::size_t body = n - lockstep::kMacBytes;
    if (n >= lockstep::kMacBytes && lockstep::verify_mac(key, e.channel, e.data.data(), body, e.data.data() + body))
      return true;
    if (count++ == 0) first = "event " + std::to_string(e.eventnum) + " (" + e.channel + ")";
    return false;
  }
};

}  // namespace

int check_log(const std::string& path, const std::string& key_file) {
  LogScan scan;
  lockstep::Key key{};
  try {
    if (!key_file.empty()) key = lockstep::load_key(key_file);
    scan = scan_log(path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-log: %s\n", e.what());
    return 2;
  }
  std::vector<std::string> problems;
  if (!scan.problem.empty()) problems.push_back(scan.problem);
  Messages m;
  Unauthenticated forged;
  for (const ScannedEvent& e : scan.events) {
    ++m.per_channel[e.channel];
    if (!key_file.empty() && !forged.authentic(key, e)) continue;  // not the run's: not judged as its record
    if (!add_event(e, m)) ++m.rec.malformed;
  }
  if (forged.count > 0)
    problems.push_back("forged: " + forged.first + " carries no valid MAC under the key " + key_file + " (" +
                       std::to_string(forged.count) + " of " + std::to_string(scan.events.size()) +
                       " events unauthenticated)");
  problems.insert(problems.end(), m.aborts.begin(), m.aborts.end());
  for (const auto& [ch, n] : m.per_channel) std::printf("%-20s %8ld messages\n", ch.c_str(), n);
  const Record& rec = m.rec;
  if (rec.run_ids.size() > 1) {
    std::string ids;
    for (auto id : rec.run_ids) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    problems.push_back("mixed: messages of " + std::to_string(rec.run_ids.size()) + " runs (run ids " + ids + ")");
  }
  problems.insert(problems.end(), rec.problems.begin(), rec.problems.end());
  if (rec.malformed > 0) problems.push_back("malformed: " + std::to_string(rec.malformed) + " messages do not decode");
  check_frames(m, problems);
  long checked = 0;
  const double worst = dense_mismatch(m, checked);
  if (!(worst <= kDenseTolerance)) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "dense output: the Taylor steps do not chain (mismatch %.3e > %.0e)", worst,
                  kDenseTolerance);
    problems.push_back(buf);
  }
  const long long last = m.ticks.empty() ? -1 : static_cast<long long>(m.ticks.rbegin()->first);
  const long long missing = last + 1 - static_cast<long long>(m.ticks.size());
  std::printf("frames 0..%lld, missing %lld, malformed %ld, summary %s\n", last, missing, rec.malformed,
              m.summaries > 0 ? "present" : "absent");
  std::printf("dense output: %ld Taylor steps chained, largest relative mismatch %.3e\n", checked, worst);
  if (rec.resends > 0 || m.other > 0)
    std::printf("resent copies %ld, messages outside the record %ld (ignored)\n", rec.resends, m.other);
  for (const auto& p : problems) std::printf("problem: %s\n", p.c_str());
  if (problems.empty()) {
    std::printf("log check: ok, one whole run\n");
    return 0;
  }
  std::fprintf(stderr, "marsim-log: %s: %s\n", path.c_str(), problems.front().c_str());
  return 1;
}

}  // namespace marsim::logger
