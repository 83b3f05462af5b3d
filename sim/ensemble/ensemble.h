// Flying many flights at once in the lanes of a vector register (the
// ensemble mode of sweeps, docs/sweeps.md): up to num_lanes jobs run in one
// thread, each on its own stack (fiber.h), each flying its flight exactly as
// alone, with its own step sizes, orders, events and ending. Where a job's
// TSI step asks for its Taylor coefficients (CompiledSeries::compute), it
// suspends; once every running job waits, the scheduler sweeps the waiting
// series, those of one kernel and order together in the lanes of a lane
// kernel (sim/taylor/compiled/lane_kernel.h), and resumes them. A job that
// ends makes room for the next.
//
// A lane's coefficients are its scalar kernel's bit for bit where the
// compiler contracts the lane kernel's multiply-adds as the scalar
// kernel's (lane_recurrences.h); sim/ensemble/test/lanes_test checks each
// flight against itself flown alone.
#pragma once

#include <functional>

namespace marsim::ensemble {

// The lanes this build's lane kernels hold: 8 with AVX-512, 4 otherwise
// (one AVX2 register; narrower instruction sets split it).
int native_lanes();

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
