// The Taylor coefficients of the flight model's tape, by the compiled
// kernels (generated at build time by gen_kernels.cc) where one applies, else
// by the interpreter (series.h). TsiPropagator uses FlightSeries<S> where it
// used Series<S>: the same calls, plus what the kernel choice needs.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "sim/model/flight_model.h"
#include "sim/taylor/compiled/kernel.h"
#include "sim/taylor/series.h"

namespace marsim {
struct TapeShape;
}

namespace marsim::taylor {

enum class Engine { kCompiled, kInterpreter };

namespace compiled {

struct Prepared;  // a kernel with what a run's model gives it (flight_series.cc)
class CompiledSeries;

// What a scheduler needs of the copy of this library a series was made by
// (one copy per instruction set, cmake/MarsimIsa.cmake): its ISA, and its
// own sweeps, compiled for that ISA, so that a flight swept by a scheduler
// runs the arithmetic it runs alone.
struct SeriesOps {
  const char* isa;  // isa::name of the copy ("baseline", "x86-64-v3", ...)
  void (*compute_alone)(CompiledSeries& s, double t0, const double* x0, int order);
  void (*compute_order0)(CompiledSeries& s, double t0, const double* x0);  // order 0 only
};

// An ensemble's scheduler (sim/ensemble): while one is set for a thread,
// CompiledSeries::compute hands it the request instead of sweeping, and it
// sweeps the series (with others of the same kernel and ISA, in lanes)
// before it returns.
class SeriesScheduler {
 public:
  virtual void compute(CompiledSeries& s, const SeriesOps& ops, double t0, const double* x0, int order) = 0;

 protected:
  ~SeriesScheduler() = default;
};
// The thread's scheduler (null: none), and setting it (null to end).
// Defined once, outside the per-ISA copies (series_scheduler.cc): a copy
// references them by their own names, so every copy sees the one pointer.
SeriesScheduler* thread_scheduler();
void set_thread_scheduler(SeriesScheduler* s);

// A kernel bound to a run's tape. double only.
class CompiledSeries {
 public:
  CompiledSeries();
  ~CompiledSeries();
  // Chooses the kernel for the run's tape (of shape `shape`, recorded for
  // `fm`). False when none applies: an order above kMaxOrder, a shape no
  // kernel was generated for, or a tape whose structure differs from the
  // kernel's (the check is the structure itself, so a kernel never runs a
  // tape it was not made from).
  bool reset(const FlightModel& fm, const TapeShape& shape, const Tape<double>& tape, int max_order);
  // All coefficients to `order`, the parameters taken from the run's tape.
  // (With a thread scheduler set, through it.)
  void compute(double t0, const double* x0, int order) {
    if (SeriesScheduler* s = thread_scheduler()) s->compute(*this, ops(), t0, x0, order);
    else compute_with(kernel(), t0, x0, order);
  }
  // The same with another build of the chosen kernel (the same signature),
  // for tests.
  void compute_with(const Kernel& k, double t0, const double* x0, int order);
  // Coefficients of node n of the run's tape: state variables and outputs.
  const double* coeffs(int n) const { return rows_[row_of_[n]]; }

  // The kernel's own tape (degrees padded) and its rows, for tests.
  const Tape<double>& kernel_tape() const;
  const double* row(int kernel_node) const { return rows_[kernel_node]; }
  const Kernel& kernel() const;
  const std::vector<double>& kernel_params() const { return prm_; }

  // What a scheduler sweeping in lanes needs (sim/ensemble): this copy's
  // sweeps (order 0 by the scalar kernel: the state into the rows, the
  // parameters, sweep0), the rows, the kernel's constants and the
  // reciprocals sweep0 computed.
  static const SeriesOps& ops();
  Rows rows() const { return rows_; }
  const double* kernel_constants() const;
  const double* reciprocals() const { return inv_.data(); }

  // Process-wide counts of reset(): kernels chosen, and tapes left to the
  // interpreter for want of one (for tests and the benchmark).
  static long num_compiled();
  static long num_fallbacks();

 private:
  bool bind(const FlightModel& fm, const TapeShape& shape, const Tape<double>& tape, int max_order);
  const Prepared* prep_ = nullptr;
  const Tape<double>* tape_ = nullptr;
  // Row arrays by kernel (their rows 64-byte aligned inside): this series'
  // own, each handed on to the next series of the same kernel in this
  // thread when this one ends.
  std::vector<std::pair<const Prepared*, std::unique_ptr<double[]>>> arrays_;
  Rows rows_ = nullptr;
  std::vector<double> prm_, inv_;
  std::vector<int> row_of_;
};

}  // namespace compiled

template <class S>
class FlightSeries {
 public:
  void reset(const Tape<S>* tape, int max_order, const FlightModel&, const TapeShape&, Engine) {
    s_.reset(tape, max_order);
  }
  void compute(const S& t0, const S* x0, int order) { s_.compute(t0, x0, order); }
  const S* coeffs(int n) const { return s_.coeffs(n); }
  const S* var(int i) const { return s_.coeffs(i); }
  const Tape<S>& tape() const { return s_.tape(); }
  int max_order() const { return s_.max_order(); }
  bool compiled() const { return false; }

 private:
  Series<S> s_;
};

template <>
class FlightSeries<double> {
 public:
  void reset(const Tape<double>* tape, int max_order, const FlightModel& fm, const TapeShape& shape,
             Engine engine) {
    tape_ = tape;
    max_order_ = max_order;
    use_compiled_ = engine == Engine::kCompiled && compiled_.reset(fm, shape, *tape, max_order);
    if (!use_compiled_) s_.reset(tape, max_order);
  }
  void compute(double t0, const double* x0, int order) {
    if (use_compiled_) compiled_.compute(t0, x0, order);
    else s_.compute(t0, x0, order);
  }
  const double* coeffs(int n) const { return use_compiled_ ? compiled_.coeffs(n) : s_.coeffs(n); }
  const double* var(int i) const { return coeffs(i); }
  const Tape<double>& tape() const { return *tape_; }
  int max_order() const { return max_order_; }
  bool compiled() const { return use_compiled_; }
  const compiled::CompiledSeries& compiled_series() const { return compiled_; }

 private:
  const Tape<double>* tape_ = nullptr;
  int max_order_ = 0;
  bool use_compiled_ = false;
  Series<double> s_;
  compiled::CompiledSeries compiled_;
};

}  // namespace marsim::taylor
