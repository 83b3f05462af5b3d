// marsim-logger's record of one run in its output folder: the frames of the
// run into run.lcmlog (each message as it was sent, with its MAC under a
// key), the trajectory sampled from each written frame into trajectory.csv,
// and at the end summary.json. Each is written as NAME.part and renamed to
// NAME only when the run is complete (summary.json last). The first failed
// write is kept (io_error) and nothing is written after it.
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "atmosphere/profile.h"
#include "lockstep/node.h"
#include "logger/frame_log.h"
#include "logger/trajectory/output_file.h"
#include "logger/trajectory/trajectory_csv.h"
#include "marsim/frame_tick_t.hpp"
#include "marsim/run_summary_t.hpp"
#include "sim/model/telemetry.h"

namespace marsim {

class RunRecorder {
 public:
  // Removes an earlier run's results from out_dir and opens the .part files.
  // The derived columns of trajectory.csv take the planet and the atmosphere
  // at the launch site (null: none); both must outlive the recorder.
  RunRecorder(const lockstep::Node& node, const std::string& out_dir, const Planet& planet,
              const atmosphere::Profile* atmosphere, double sample_s);

  logger::FrameLog& frames() { return frames_; }
  const std::string& io_error() const { return io_error_; }  // empty: every write so far succeeded
  const std::string& log_path() const { return log_path_; }

  // The clock's summary (typed fields and JSON text), as last received.
  run_summary_t& summary() { return summary_; }
  bool summary_written() const { return summary_written_; }

  // Writes the frames that are complete and flushes the log and the CSV.
  void flush_ready();
  // The whole run is written: the final frame and the summary, then close,
  // check and rename into place. Once only.
  void finish(std::int64_t final_frame, std::int64_t run_id);

 private:
  void write(const logger::RawMessage& r);
  void start_frame(const frame_tick_t& t);
  void flush_log();
  void log_failed(const char* what);
  template <class F>
  void checked(F&& f);

  const lockstep::Node& node_;
  std::string log_path_, csv_path_, summary_path_;
  std::unique_ptr<output::OutputFile> csv_;
  std::unique_ptr<lcm::LogFile> log_;
  std::string io_error_;  // the first failed write: the run stops on it
  std::unique_ptr<TrajectoryCsv> trajectory_;
  // The frame being logged: its start, Taylor steps and events.
  bool started_ = false;
  double frame_t_s_ = 0;
  State frame_x_{};
  std::vector<TaylorStepRecord> frame_steps_;
  std::vector<FlightEvent> frame_events_;
  run_summary_t summary_{};
  bool summary_written_ = false;
  logger::FrameLog frames_;
};

}  // namespace marsim
