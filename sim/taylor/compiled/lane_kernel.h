// The compiled Taylor kernels over lanes: the same recurrences as kernel.h's,
// written by the same emitter from the same tapes (emit.h, KernelForm
// kLaneForm), over a vector of doubles, one independent flight a lane
// (sim/ensemble flies a sweep's cases so). Only orders K >= 1: order 0
// (libm's functions, the hoisted reciprocals) is each lane's own scalar
// kernel's sweep0, whose rows the caller gathers into the lanes.
#pragma once

#include <cstdint>

#include "sim/taylor/compiled/kernel.h"

namespace marsim::taylor::compiled::lanes {

// Lanes a vector holds: 4 (one AVX2 register). The lane kernels are built
// for x86-64-v3 only (sim/ensemble/CMakeLists.txt); the scheduler, built
// for the baseline, only moves these vectors through memory.
inline constexpr int kLanes = 4;
typedef double Lane __attribute__((vector_size(8 * kLanes)));
using LaneRows = Lane (*)[kStride];
// Order K of every node that is not a constant series, in every lane: rows
// hold order 0 and orders below K of every lane; kc and inv are each lane's
// constants and reciprocals (a lane's sweep0 computed them).
using LaneSweepK = void (*)(LaneRows c, const Lane* kc, const Lane* inv);

struct LaneKernel {
  std::uint64_t signature;  // the scalar kernel's (signature.h)
  int num_nodes;
  int num_params;
  int num_inv;
  std::uint64_t shape;
  const void* no_sweep0;     // null: order 0 is the scalar kernel's
  LaneSweepK sweep[kMaxOrder + 1];  // [0] unused; null above the orders generated
};

// Every generated lane kernel (generated, sim/ensemble's library).
int num_kernels();
const LaneKernel& kernel(int i);

// One ISA's copy of the lane kernels (its symbols renamed, as the
// propagators' copies, cmake/MarsimIsa.cmake): what its entry,
// marsim_lane_entry_TAG (sim/ensemble/lane_entry.cc), gives.
struct LaneTable {
  const char* isa;  // isa::name of the ISA it is compiled for
  int (*num_kernels)();
  const LaneKernel& (*kernel)(int i);
};

}  // namespace marsim::taylor::compiled::lanes
