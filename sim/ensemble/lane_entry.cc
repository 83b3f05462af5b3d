// The entry of one ISA's copy of the lane kernels (CMakeLists.txt), the one
// symbol of the copy that keeps its name: the copy's table, for ensemble.cc.
#include "sim/taylor/compiled/lane_kernel.h"

#define MARSIM_LANE_CAT2(a, b) a##b
#define MARSIM_LANE_CAT(a, b) MARSIM_LANE_CAT2(a, b)

extern "C" const marsim::taylor::compiled::lanes::LaneTable* MARSIM_LANE_CAT(marsim_lane_entry_,
                                                                             MARSIM_ISA_VARIANT)() {
  namespace l = marsim::taylor::compiled::lanes;
  static const l::LaneTable table{MARSIM_ISA_VARIANT_NAME, &l::num_kernels, &l::kernel};
  return &table;
}
