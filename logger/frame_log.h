// The logger's record of a run, frame by frame: messages arrive in any
// order and more than once (resends); a frame is written once it is
// complete (its tick, command and atmosphere, and as many Taylor steps and
// events as the next tick says it had: indices 0 to count-1; others are
// never written), in a canonical order: tick, command, atmosphere, then
// steps and events by time. So no frame is missing and two runs give the
// same bytes.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "marsim/frame_tick_t.hpp"
#include "marsim/run_summary_t.hpp"

namespace marsim::logger {

// One message as received: its channel, bytes and simulation time [s]
// (the log's timestamp).
struct RawMessage {
  std::string channel;
  std::vector<unsigned char> bytes;
  double t_s = 0;
};

template <class Msg>
RawMessage encode(const std::string& channel, const Msg& m, double t_s) {
  RawMessage r{channel, std::vector<unsigned char>(m.getEncodedSize()), t_s};
  m.encode(r.bytes.data(), 0, static_cast<int>(r.bytes.size()));
  return r;
}

class FrameLog {
 public:
  // write: one message into the log; row: the frame's state, once written.
  FrameLog(std::function<void(const RawMessage&)> write, std::function<void(const frame_tick_t&)> row);

  // Frames up to written() are in the log; later messages for them are resends.
  std::int64_t written() const { return written_; }

  // Messages for frames more than kFrameWindow past the last written one
  // (or with a negative index) can not be the run's: add_* returns false
  // and stores nothing. Resends of written frames return true.
  static constexpr std::int64_t kFrameWindow = 16;
  bool in_window(std::int64_t frame) const { return frame <= written_ + kFrameWindow; }

  bool add_tick(const frame_tick_t& tick);
  bool add_command(std::int64_t frame, RawMessage m);
  bool add_atmosphere(std::int64_t frame, RawMessage m);
  bool add_taylor_step(std::int64_t frame, int index, RawMessage m);
  bool add_event(std::int64_t frame, int index, RawMessage m);

  // Writes every frame that is complete, in order; returns how many.
  int flush_ready();
  // The final frame: its tick, then the summary message at its time.
  void finish(std::int64_t final_frame, const run_summary_t& summary);

 private:
  struct Frame {
    bool has_tick = false, has_command = false, has_atmosphere = false;
    frame_tick_t tick;
    RawMessage tick_raw, command, atmosphere;
    std::map<int, RawMessage> telemetry, events;
  };
  bool complete(std::int64_t k) const;

  std::function<void(const RawMessage&)> write_;
  std::function<void(const frame_tick_t&)> row_;
  std::map<std::int64_t, Frame> frames_;
  std::int64_t written_ = -1;
};

}  // namespace marsim::logger
