// The one table of the tape's operations: every operation is one row, and
// everything that knows an operation is derived from it: the `Op` enum
// (tape.h), the interpreter's recurrences (series.h), the fast recurrences
// compiled from the table (compiled/fast_ops.h) and the code the kernel
// generator writes (compiled/emit.h, which writes each row's forms as text).
// Adding an operation is adding a row (and its helper in series.h's detail::
// and recurrences.h's rec:: if the formula is new).
//
//   X(name, arity, order0, exact, fast, reciprocal)
//
// name: the Op. arity: how many of its operands are nodes (Node::a, b);
// leaves (arity 0) have no recurrence (series.h and emit.h set their
// order 0: a variable's x0, the time t0 (and order 1: 1), a constant c, a
// parameter's value), their forms are 0. The forms are C++ expressions in
//   W, F, G  the coefficient rows of the node and of its operands a and b,
//   C        the node's constant (Node::c),
//   K        the order (a run-time int in the interpreter, a template
//            argument in the generated code),
//   R        the reciprocal the fast form uses, 1 / (reciprocal), computed
//            once per step at order 0 (`none`: it uses none),
//   d::      series.h's exact helpers, rec:: recurrences.h's fast ones,
//   fn::     the elementary functions (std:: in the generated code).
// order0 is coefficient 0; exact is coefficient K >= 1 as the interpreter
// computes it (the generator's --exact form, bit for bit the interpreter);
// fast is coefficient K >= 1 as the generated kernels compute it (the same
// formula, rounded differently: hoisted reciprocals, 1/K, vector sums).
// The recurrences are those of thesis eqs. 5.88-5.94 (Jorba and Zou 2005).
// The rows' order is the enum's, which the tape signatures hash: append.
#pragma once

// clang-format off
#define MARSIM_TAYLOR_OPS(X)                                                                           \
  /* state variable number a */                                                                        \
  X(kVar, 0, 0, 0, 0, none)                                                                            \
  /* the independent variable t */                                                                     \
  X(kTime, 0, 0, 0, 0, none)                                                                           \
  /* constant c */                                                                                     \
  X(kConst, 0, 0, 0, 0, none)                                                                          \
  /* a + b */                                                                                          \
  X(kAdd, 2, F[0] + G[0], F[K] + G[K], F[K] + G[K], none)                                              \
  /* a - b */                                                                                          \
  X(kSub, 2, F[0] - G[0], F[K] - G[K], F[K] - G[K], none)                                              \
  /* a * b */                                                                                          \
  X(kMul, 2, d::mul(F, G, 0), d::mul(F, G, K), rec::mul<K>(F, G), none)                                \
  /* a / b */                                                                                          \
  X(kDiv, 2, d::div(F, G, W, 0), d::div(F, G, W, K), rec::div<K>(F, G, W, R), G[0])                    \
  /* a + c */                                                                                          \
  X(kAddC, 1, F[0] + C, F[K], F[K], none)                                                              \
  /* c - a */                                                                                          \
  X(kCSub, 1, C - F[0], -F[K], -F[K], none)                                                            \
  /* c * a */                                                                                          \
  X(kMulC, 1, C * F[0], C * F[K], C * F[K], none)                                                      \
  /* c / a */                                                                                          \
  X(kCDiv, 1, d::cdiv(C, F, W, 0), d::cdiv(C, F, W, K), rec::cdiv<K>(F, W, R), F[0])                   \
  /* a * a */                                                                                          \
  X(kSqr, 1, d::sqr(F, 0), d::sqr(F, K), rec::sqr<K>(F), none)                                         \
  /* sqrt(a) (its reciprocal reads W[0]: computed after it) */                                         \
  X(kSqrt, 1, fn::sqrt(F[0]), d::sqrt(F, W, K), rec::sqrt<K>(F, W, R), 2.0 * W[0])                     \
  /* a ^ c (c not an integer 0, 1, 2) */                                                               \
  X(kPow, 1, fn::pow(F[0], C), d::pow(F, W, C, K), rec::pow<K>(F, W, C, R), F[0])                      \
  /* exp(a) */                                                                                         \
  X(kExp, 1, fn::exp(F[0]), d::exp(F, W, K), rec::exp<K>(F, W), none)                                  \
  /* log(a) */                                                                                         \
  X(kLog, 1, fn::log(F[0]), d::log(F, W, K), rec::log<K>(F, W, R), F[0])                               \
  /* sin(a); its partner cos(a) is node b */                                                           \
  X(kSin, 2, fn::sin(F[0]), d::sin_from_cos(F, G, K), rec::sin_from_cos<K>(F, G), none)                \
  /* cos(a); its partner sin(a) is node b */                                                           \
  X(kCos, 2, fn::cos(F[0]), -d::sin_from_cos(F, G, K), -rec::sin_from_cos<K>(F, G), none)              \
  /* parameter number a: a constant whose value is set per step */                                     \
  X(kParam, 0, 0, 0, 0, none)                                                                          \
  /* a + b, b a constant series (parameter or function of them) */                                     \
  X(kAddP, 2, F[0] + G[0], F[K], F[K], none)                                                           \
  /* a - b, b a constant series */                                                                     \
  X(kSubP, 2, F[0] - G[0], F[K], F[K], none)                                                           \
  /* b - a, b a constant series */                                                                     \
  X(kPSub, 2, G[0] - F[0], -F[K], -F[K], none)                                                         \
  /* a * b, b a constant series */                                                                     \
  X(kMulP, 2, F[0] * G[0], F[K] * G[0], F[K] * G[0], none)                                             \
  /* a / b, b a constant series */                                                                     \
  X(kDivP, 2, F[0] / G[0], F[K] / G[0], F[K] * R, G[0])                                                \
  /* b / a, b a constant series */                                                                     \
  X(kPDiv, 2, d::cdiv(G[0], F, W, 0), d::cdiv(G[0], F, W, K), rec::cdiv<K>(F, W, R), F[0])
// clang-format on

#include <cstdint>

namespace marsim::taylor {

enum class Op : std::uint8_t {
#define MARSIM_TAYLOR_OP_ENUM(name, arity, order0, exact, fast, reciprocal) name,
  MARSIM_TAYLOR_OPS(MARSIM_TAYLOR_OP_ENUM)
#undef MARSIM_TAYLOR_OP_ENUM
};

// One row's description, for code that walks the table (the generator, the
// tests, messages): the forms as text, as written in the row.
struct OpInfo {
  const char* name;
  int arity;
  const char* order0;
  const char* exact;
  const char* fast;
  const char* reciprocal;  // "none": no reciprocal
};

inline constexpr OpInfo kOps[] = {
#define MARSIM_TAYLOR_OP_INFO(name, arity, order0, exact, fast, reciprocal) \
  {#name, arity, #order0, #exact, #fast, #reciprocal},
    MARSIM_TAYLOR_OPS(MARSIM_TAYLOR_OP_INFO)
#undef MARSIM_TAYLOR_OP_INFO
};
inline constexpr int kNumOps = static_cast<int>(sizeof kOps / sizeof kOps[0]);

constexpr const OpInfo& op_info(Op op) { return kOps[static_cast<int>(op)]; }
// A leaf: a variable, the time, a constant or a parameter (no recurrence).
constexpr bool is_leaf(Op op) { return op_info(op).arity == 0; }

}  // namespace marsim::taylor
