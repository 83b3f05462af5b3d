#include "logger/run_recorder.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "lockstep/channels.h"
#include "marsim/event_t.hpp"
#include "marsim/taylor_step_t.hpp"
#include "sim/model/lcm/telemetry_codec.h"

namespace marsim {

RunRecorder::RunRecorder(const lockstep::Node& node, const std::string& out_dir, const Planet& planet,
                         const atmosphere::Profile* atmosphere, double sample_s)
    : node_(node),
      log_path_(out_dir + "/run.lcmlog"),
      csv_path_(out_dir + "/trajectory.csv"),
      summary_path_(out_dir + "/summary.json"),
      frames_([this](const logger::RawMessage& r) { write(r); },
              [this](const frame_tick_t& t) { start_frame(t); }) {
  // An earlier run's results go first: this folder will hold this run's.
  for (const auto& p : {summary_path_, log_path_, csv_path_}) output::remove_result(p);
  csv_ = std::make_unique<output::OutputFile>(csv_path_);
  csv_->keep_partial();
  log_ = std::make_unique<lcm::LogFile>(log_path_ + ".part", "w");
  if (!log_->good()) throw output::OutputError("cannot create " + log_path_ + ".part: " + std::strerror(errno));
  trajectory_ = std::make_unique<TrajectoryCsv>(csv_->get(), planet, atmosphere, sample_s);
}

void RunRecorder::log_failed(const char* what) {
  if (io_error_.empty()) io_error_ = std::string(what) + " " + log_path_ + ".part: " + std::strerror(errno);
}

void RunRecorder::flush_log() {
  errno = 0;
  if (std::fflush(log_->getFilePtr()) != 0 || std::ferror(log_->getFilePtr())) log_failed("cannot write");
}

// A write into the CSV, its failure kept.
template <class F>
void RunRecorder::checked(F&& f) {
  if (!io_error_.empty()) return;
  try {
    f();
  } catch (const output::OutputError& e) {
    io_error_ = e.what();
  }
}

// The log holds each message as it was sent: with a key, its MAC after it
// (the frame log keeps the authenticated bytes only, and re-encodes the tick
// and the summary). The frame's Taylor steps and events are kept for its row.
void RunRecorder::write(const logger::RawMessage& r) {
  if (!io_error_.empty()) return;
  const int n = static_cast<int>(r.bytes.size());
  if (r.channel == lockstep::kTaylor) {
    taylor_step_t m;
    if (m.decode(r.bytes.data(), 0, n) == n) frame_steps_.push_back(net::from_message(m));
  } else if (r.channel == lockstep::kEvent) {
    event_t m;
    if (m.decode(r.bytes.data(), 0, n) == n) frame_events_.push_back(net::from_message(m));
  }
  std::vector<unsigned char> bytes = r.bytes;
  const std::vector<unsigned char> tag = node_.mac_of(r.channel, r.bytes);
  bytes.insert(bytes.end(), tag.begin(), tag.end());
  lcm::LogEvent ev;
  ev.eventnum = 0;
  ev.timestamp = static_cast<int64_t>(std::llround(r.t_s * 1e6));
  ev.channel = r.channel;
  ev.datalen = static_cast<int32_t>(bytes.size());
  ev.data = bytes.data();
  errno = 0;
  if (log_->writeEvent(&ev) != 0) log_failed("cannot write");
}

// Each tick starts a frame: the one before it is complete, its rows go out.
void RunRecorder::start_frame(const frame_tick_t& t) {
  if (!io_error_.empty()) return;
  const auto& st = t.state;
  checked([&] {
    if (started_) trajectory_->frame(frame_t_s_, frame_x_, frame_steps_, frame_events_);
    frame_t_s_ = st.t_s;
    for (int i = 0; i < 3; ++i) {
      frame_x_[i] = st.r_I[i];
      frame_x_[3 + i] = st.v_I[i];
    }
    frame_x_[6] = st.mass_kg;
    if (!started_) trajectory_->start(frame_x_);
    started_ = true;
  });
  frame_steps_.clear();
  frame_events_.clear();
}

// Each frame is flushed as it is written: a log cut by a crash stays readable.
void RunRecorder::flush_ready() {
  if (frames_.flush_ready() > 0) {
    flush_log();
    checked([&] { csv_->flush(); });
  }
}

void RunRecorder::finish(std::int64_t final_frame, std::int64_t run_id) {
  if (summary_written_) return;
  run_summary_t m = summary_;
  m.run_id = run_id;
  frames_.finish(final_frame, m);
  flush_log();
  log_.reset();  // closes the log (its writes are flushed and checked above)
  checked([&] { csv_->close(); });
  checked([&] {
    output::OutputFile js(summary_path_);
    js.write(summary_.summary_json);
    js.close();
    output::commit_part(log_path_);
    csv_->commit();
    js.commit();  // last: summary.json says the run is whole
  });
  summary_written_ = true;
}

}  // namespace marsim
