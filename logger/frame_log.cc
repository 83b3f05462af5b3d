#include "logger/frame_log.h"

#include <utility>

#include "lockstep/node.h"

namespace marsim::logger {

FrameLog::FrameLog(std::function<void(const RawMessage&)> write, std::function<void(const frame_tick_t&)> row)
    : write_(std::move(write)), row_(std::move(row)) {}

void FrameLog::add_tick(const frame_tick_t& t) {
  if (t.frame <= written_) return;
  Frame& f = frames_[t.frame];
  if (f.has_tick) return;
  f.tick = t;
  f.has_tick = true;
  // Re-encoded from the decoded tick: identical bytes (LCM encoding is canonical).
  f.tick_raw = encode(lockstep::kTick, t, t.t_s);
}

void FrameLog::add_command(std::int64_t frame, RawMessage m) {
  if (frame <= written_) return;
  Frame& f = frames_[frame];
  if (!f.has_command) {
    f.command = std::move(m);
    f.has_command = true;
  }
}

void FrameLog::add_atmosphere(std::int64_t frame, RawMessage m) {
  if (frame <= written_) return;
  Frame& f = frames_[frame];
  if (!f.has_atmosphere) {
    m.t_s = f.has_tick ? f.tick.t_s : 0.0;
    f.atmosphere = std::move(m);
    f.has_atmosphere = true;
  }
}

void FrameLog::add_taylor_step(std::int64_t frame, int index, RawMessage m) {
  if (frame <= written_) return;
  frames_[frame].telemetry.emplace(index, std::move(m));
}

void FrameLog::add_event(std::int64_t frame, int index, RawMessage m) {
  if (frame <= written_) return;
  frames_[frame].events.emplace(index, std::move(m));
}

bool FrameLog::complete(std::int64_t k) const {
  auto it = frames_.find(k), nx = frames_.find(k + 1);
  if (it == frames_.end() || nx == frames_.end() || !it->second.has_tick || !nx->second.has_tick) return false;
  const Frame& f = it->second;
  const frame_tick_t& next = nx->second.tick;
  return f.has_command && f.has_atmosphere && static_cast<int>(f.telemetry.size()) == next.prev_telemetry_count &&
         static_cast<int>(f.events.size()) == next.prev_event_count;
}

int FrameLog::flush_ready() {
  int n = 0;
  while (complete(written_ + 1)) {
    Frame& f = frames_[written_ + 1];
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
