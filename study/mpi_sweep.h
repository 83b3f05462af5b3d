// A sweep over MPI ranks (built when Boost.MPI is found): rank 0 hands out
// case indices one at a time to whichever rank asks (dynamic load
// balancing: cases differ a thousandfold in cost), gathers the rows and
// writes the same file run_local writes; ranks 1..N-1 fly the cases.
#pragma once

#include <string>

#include "study/engine.h"

namespace marsim::study {

// Returns -1 on rank 0 (totals in *tot: the caller reports), the exit code
// of the rank otherwise. With one rank, runs locally. Rank 0 writes (or
// resumes) out_path with `head` (result_file_head).
int run_mpi(const SweepSpec& sp, const std::string& out_path, const FileHead& head, const SweepOptions& opt,
            SweepTotals* tot);

}  // namespace marsim::study
