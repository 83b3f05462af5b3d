// Running a sweep's cases: on a pool of threads in this process (or, in
// study/mpi_sweep.h, on MPI ranks), the rows written in case order as soon
// as every earlier case is written, so the file is the same for any number
// of workers and any order of completion.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "study/csv_file.h"
#include "study/inputs.h"
#include "study/run_case.h"

namespace marsim::study {

// Rows that finished early wait here until their predecessors are written.
class OrderedRows {
 public:
  explicit OrderedRows(long first) : next_(first) {}
  void put(CaseRow row);
  // Writes every row whose predecessors are written; waits up to `wait`
  // for one. Returns how many it wrote.
  long write_ready(CsvFile& out, std::chrono::milliseconds wait, long* failed);
  long next() const { return next_; }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<long, CaseRow> rows_;
  long next_;
};

// The progress line on stderr: done, failed, rate, time left.
class Progress {
 public:
  Progress(long total, long first, bool enabled);
  void update(long done, long failed, bool final = false);

 private:
  long total_, first_;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

struct SweepOptions {
  int workers = 0;       // 0: every core
  // Flights at once in each worker, in the lanes of the lane kernels
  // (sim/ensemble/ensemble.h; each case's row the same as flown alone);
  // 1: one at a time. --timing (either) flies one at a time.
  int lanes = 1;
  bool resume = false;
  int timing_repeats = 0;  // > 0: --timing serial, one worker, best of this many
  // --timing interleaved: one worker; every case flown once for its row,
  // then every flight timed by bench/timing's protocol, round-robin over
  // the cases: `timing_rounds` rounds a repeat, `interleaved_repeats`
  // repeats (the rows get cpu_s_min and cpu_s_spread; sp.timing_columns).
  bool interleaved = false;
  int timing_rounds = 9;
  int interleaved_repeats = 3;
  bool progress = true;
};

// The lanes a worker flies in: opt.lanes, one under --timing.
inline int lanes_of(const SweepOptions& opt) {
  return opt.timing_repeats > 0 || opt.interleaved ? 1 : std::max(1, opt.lanes);
}

struct SweepTotals {
  long cases = 0, resumed = 0, run = 0, failed = 0;
  bool interrupted = false;
};

// Set from a signal handler: stop handing out cases, finish the running
// ones, write them, return.
extern std::atomic<bool> g_stop_requested;

// Runs cases [first, end) of sp on a thread pool, writing rows to out.
SweepTotals run_local(const SweepSpec& sp, CsvFile& out, const SweepOptions& opt);

// The flights' timings by the interleaved protocol (bench/timing): each
// flight warmed, batched to >= 5 ms of thread CPU time, then timed in
// rounds over all flights in turn; per flight the minimum over every round
// of every repeat [s a flight] and the spread of the repeats' minima
// (max/min - 1), and every round's figure.
struct FlightTiming {
  double min_s = 0, spread = 0;
  std::vector<double> round_s;
};
std::vector<FlightTiming> time_interleaved(const std::vector<std::function<void()>>& flights, int rounds,
                                           int repeats);

// The best (least wall_s) of `repeats` runs of a case: --timing serial.
CaseRow run_case_timed(const SweepSpec& sp, const Case& c, ReferenceCache* refs, AtmosphereCache* atm, int repeats);

std::string csv_header(const SweepSpec& sp);

// The result file of sp flown from `inputs` (record_inputs): the record,
// the header, and what --resume checks (the record, then every row: its
// column count, index, case and point, axis values, sample and draws,
// method, tolerance and ended_by).
FileHead result_file_head(const SweepSpec& sp, const std::vector<Input>& inputs);

}  // namespace marsim::study
