// Flying many flights at once in the lanes of a vector register (the
// ensemble mode of sweeps, docs/sweeps.md): up to num_lanes jobs run in one
// thread, each on its own stack (fiber.h), each flying its flight exactly as
// alone, with its own step sizes, orders, events and ending. Where a job's
// TSI step asks for its Taylor coefficients (CompiledSeries::compute), it
// suspends; once every running job waits, the scheduler sweeps the waiting
// series, those of one kernel, order and instruction set together in the
// lanes of a lane kernel compiled for that ISA
// (sim/taylor/compiled/lane_kernel.h), and resumes them. A job that
// ends makes room for the next.
//
// A lane's coefficients are its scalar kernel's bit for bit where the
// compiler contracts the lane kernel's multiply-adds as the scalar
// kernel's (lane_recurrences.h); sim/ensemble/test/lanes_test checks each
// flight against itself flown alone.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace marsim::ensemble {

// The lanes a lane kernel holds: 4 (one AVX2 register).
int native_lanes();

// The instruction sets (isa::name) this build has lane kernels for:
// x86-64-v3 when MARSIM_ISAS has it, none in the sanitizer and exact builds
// (sim/ensemble/CMakeLists.txt). A flight of another ISA, or of a kernel or
// order without a lane kernel, still runs inside run_in_lanes, alone: each
// of its sweeps by its own scalar kernel (LaneStats::scalar_sweeps).
std::vector<std::string> lane_isas();
bool has_lanes(const std::string& isa);

// What the scheduler did (for tests and benchmarks).
struct LaneStats {
  long lane_groups = 0;       // lane kernel sweeps (each to its order)
  long lanes_filled = 0;      // the series swept in them
  long scalar_sweeps = 0;     // a series swept alone (no partner, or not in the lane kernels)
  long jobs = 0;
};

// The next job, or false when there is none.
using NextJob = std::function<bool(std::function<void()>* job)>;

// Runs the jobs `next` gives, up to num_lanes at a time, in this thread,
// until next() gives none and every job has ended; returns when all have.
// num_lanes 1 runs each job alone, as a plain call. A job that throws ends
// the run: no further jobs are taken, the running ones finish, then the
// first exception is rethrown. `stats`, when given, is added to.
// max_wait: rounds a series may wait for its group to fill (0: every
// waiting series is swept every round).
void run_in_lanes(int num_lanes, const NextJob& next, LaneStats* stats = nullptr, int max_wait = 2);

}  // namespace marsim::ensemble
