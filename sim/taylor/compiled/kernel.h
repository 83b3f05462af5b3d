// The interface of the generated Taylor kernels (emit.h writes them, at
// build time, from the tapes a generator records: for the flight model,
// sim/propagators/compiled/gen_kernels.cc).
//
// A kernel runs the recurrences of one tape, node by node in tape order,
// as straight-line code: one function per order K (a template argument, so
// each product or quotient is a loop of known length), every node a row of
// a fixed-stride coefficient array, parameters and constants plain doubles
// read from arrays. Its signature is the tape's structure (signature.h); it
// applies to any tape of that structure, whatever the constants' values.
// What the tape models is the generator's: a kernel carries only an opaque
// id of the shape it was recorded for, which the generator's side defines.
#pragma once

#include <cstdint>

namespace marsim::taylor::compiled {

inline constexpr int kMaxOrder = 20;  // the order rule picks 20 at tolerance 3.1e-17, 15 at 1e-12
// Coefficients per node row (>= kMaxOrder + 1). Not 32: rows 256 bytes
// apart put every row's orders 0-15 in the same half of the L1 sets.
inline constexpr int kStride = 24;

using Rows = double (*)[kStride];
// Order 0 of every node: rows of the state variables already hold x0.
// kc: the tape's constants by node (Node::c), prm: the parameters, inv:
// scratch for hoisted reciprocals, t0: the time.
using Sweep0 = void (*)(Rows c, const double* kc, const double* prm, double* inv, double t0);
// Order K >= 1 of every node that is not a constant series (the state's
// order K first, from the derivatives' order K - 1).
using SweepK = void (*)(Rows c, const double* kc, const double* inv);

struct Kernel {
  std::uint64_t signature;
  int num_nodes;
  int num_params;
  int num_inv;
  // The shape the kernel was generated for, as its generator numbers
  // shapes (for the flight: sim/propagators/compiled/shapes.h), for tests
  // and reports.
  std::uint64_t shape;
  Sweep0 sweep0;
  SweepK sweep[kMaxOrder + 1];  // [0] unused
};

// Every generated kernel (kernels.cc, generated).
int num_kernels();
const Kernel& kernel(int i);

// The same kernels in series.h's exact arithmetic (gen_kernels --exact),
// built for compiled_kernels_test only.
namespace exact {
int num_kernels();
const Kernel& kernel(int i);
}  // namespace exact

}  // namespace marsim::taylor::compiled
