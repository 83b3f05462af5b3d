#include "logger/frame_log.h"

#include <iterator>
#include <utility>

#include "lockstep/node.h"

namespace marsim::logger {

FrameLog::FrameLog(std::function<void(const RawMessage&)> write, std::function<void(const frame_tick_t&)> row)
    : write_(std::move(write)), row_(std::move(row)) {}

bool FrameLog::add_tick(const frame_tick_t& t) {
  if (!in_window(t.frame)) return false;
  if (t.frame <= written_) return true;
  Frame& f = frames_[t.frame];
  if (f.has_tick) return true;
  f.tick = t;
  f.has_tick = true;
  // Re-encoded from the decoded tick: identical bytes (LCM encoding is canonical).
  f.tick_raw = encode(lockstep::kTick, t, t.t_s);
  return true;
}

bool FrameLog::add_command(std::int64_t frame, RawMessage m) {
  if (!in_window(frame)) return false;
  if (frame <= written_) return true;
  Frame& f = frames_[frame];
  if (!f.has_command) {
    f.command = std::move(m);
    f.has_command = true;
  }
  return true;
}

bool FrameLog::add_atmosphere(std::int64_t frame, RawMessage m) {
  if (!in_window(frame)) return false;
  if (frame <= written_) return true;
  Frame& f = frames_[frame];
  if (!f.has_atmosphere) {
    m.t_s = f.has_tick ? f.tick.t_s : 0.0;
    f.atmosphere = std::move(m);
    f.has_atmosphere = true;
  }
  return true;
}

bool FrameLog::add_taylor_step(std::int64_t frame, int index, RawMessage m) {
  if (!in_window(frame) || index < 0) return false;
  if (frame <= written_) return true;
  frames_[frame].telemetry.emplace(index, std::move(m));
  return true;
}

bool FrameLog::add_event(std::int64_t frame, int index, RawMessage m) {
  if (!in_window(frame) || index < 0) return false;
  if (frame <= written_) return true;
  frames_[frame].events.emplace(index, std::move(m));
  return true;
}

namespace {

// Whether `m` holds every index 0 to n-1 (it may hold others: not the run's).
template <class Map>
bool holds_first(const Map& m, int n) {
  return n >= 0 && std::distance(m.begin(), m.lower_bound(n)) == n;
}

}  // namespace

bool FrameLog::complete(std::int64_t k) const {
  auto it = frames_.find(k), nx = frames_.find(k + 1);
  if (it == frames_.end() || nx == frames_.end() || !it->second.has_tick || !nx->second.has_tick) return false;
  const Frame& f = it->second;
  const frame_tick_t& next = nx->second.tick;
  return f.has_command && f.has_atmosphere && holds_first(f.telemetry, next.prev_telemetry_count) &&
         holds_first(f.events, next.prev_event_count);
}

int FrameLog::flush_ready() {
  int n = 0;
  while (complete(written_ + 1)) {
    Frame& f = frames_[written_ + 1];
    const frame_tick_t& next = frames_[written_ + 2].tick;
    f.telemetry.erase(f.telemetry.lower_bound(next.prev_telemetry_count), f.telemetry.end());
    f.events.erase(f.events.lower_bound(next.prev_event_count), f.events.end());
    f.command.t_s = f.atmosphere.t_s = f.tick.t_s;
    write_(f.tick_raw);
    row_(f.tick);
    write_(f.command);
    write_(f.atmosphere);
    // Telemetry and events in time order (both already are, by index).
    auto ti = f.telemetry.begin();
    auto ei = f.events.begin();
    while (ti != f.telemetry.end() || ei != f.events.end()) {
      if (ei == f.events.end() || (ti != f.telemetry.end() && ti->second.t_s <= ei->second.t_s))
        write_((ti++)->second);
      else
        write_((ei++)->second);
    }
    ++written_;
    frames_.erase(written_);
    ++n;
  }
  return n;
}

void FrameLog::finish(std::int64_t final_frame, const run_summary_t& summary) {
  const Frame& last = frames_[final_frame];
  write_(last.tick_raw);
  row_(last.tick);
  write_(encode(lockstep::kSummary, summary, last.tick.t_s));
}

}  // namespace marsim::logger
