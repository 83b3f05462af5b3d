// The table's fast forms (ops.h) compiled as functions of the order K, the
// recurrences the generated kernels run, here callable per operation: for
// tests that hold every operation's fast form to a closed-form series and
// to the exact form without generating a kernel.
#pragma once

#include "sim/taylor/compiled/recurrences.h"
#include "sim/taylor/ops.h"
#include "sim/taylor/series.h"

namespace marsim::taylor::compiled {

// 1 / (the row's reciprocal), the R of its fast form, from the node's row
// W (order 0 known) and its operands' F, G; 1 for a row that uses none.
inline double fast_reciprocal(Op op, const double* W, const double* F, const double* G) {
  [[maybe_unused]] const double none = 1.0;
  switch (op) {
#define MARSIM_TAYLOR_FAST_R(name, arity, order0, exact, fast, reciprocal) \
  case Op::name:                                                           \
    return 1.0 / (reciprocal);
    MARSIM_TAYLOR_OPS(MARSIM_TAYLOR_FAST_R)
#undef MARSIM_TAYLOR_FAST_R
  }
  return 0.0;
}

// Coefficient K >= 1 of a node of operation op, in the fast form: W its row
// (orders < K known), F and G its operands', C its constant, R its
// reciprocal (fast_reciprocal). A leaf gives 0.
template <int K>
double fast_coefficient(Op op, const double* W, const double* F, const double* G, double C, double R) {
  namespace d = taylor::detail;
  switch (op) {
#define MARSIM_TAYLOR_FAST_K(name, arity, order0, exact, fast, reciprocal) \
  case Op::name:                                                           \
    return arity > 0 ? double(fast) : 0.0;
    MARSIM_TAYLOR_OPS(MARSIM_TAYLOR_FAST_K)
#undef MARSIM_TAYLOR_FAST_K
  }
  return 0.0;
}

}  // namespace marsim::taylor::compiled
