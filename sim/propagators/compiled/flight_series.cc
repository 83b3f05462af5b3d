#include "sim/propagators/compiled/flight_series.h"

#include <atomic>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include "sim/propagators/compiled/shapes.h"
#include "sim/propagators/isa_entry.h"
#include "sim/taylor/compiled/signature.h"

namespace marsim::taylor::compiled {

// A kernel with the tape it runs, recorded for a run's model (the kernel
// reads its constants from it) and how the run's tape maps onto it: which
// of the run's parameters each kernel parameter is (or zero, a padded
// coefficient), and which kernel node each run output is.
struct Prepared {
  const Kernel* kernel = nullptr;
  std::unique_ptr<Tape<double>> tape;
  std::vector<double> kc;
  std::vector<int> param_of;  // kernel parameter -> run parameter, -1: zero
  int run_params = 0;         // how many parameters the run's tape has
};

namespace {

const Kernel* find_kernel(std::uint64_t sig) {
#ifdef MARSIM_NO_BASELINE_KERNELS
  // A build without the baseline (MARSIM_ISAS): its flights run in another
  // copy (isa::resolve refuses the baseline), this copy's TSI interpreted.
  (void)sig;
  return nullptr;
#else
  static const std::unordered_map<std::uint64_t, const Kernel*> by_signature = [] {
    std::unordered_map<std::uint64_t, const Kernel*> m;
    for (int i = 0; i < num_kernels(); ++i) m.emplace(kernel(i).signature, &kernel(i));
    return m;
  }();
  auto it = by_signature.find(sig);
  return it == by_signature.end() ? nullptr : it->second;
#endif
}

// Parameter layouts, by tagging every input number with its own code and
// reading append_param_values' output (so the mapping follows whatever
// order ParamInputs uses).
std::vector<double> tagged_params(const TapeShape& s, int t_degree, int rho_degree) {
  atmosphere::Region reg;
  reg.temperature_K.degree = t_degree;
  reg.ln_density.degree = rho_degree;
  reg.temperature_K.mid_m = 1001;
  reg.temperature_K.inv_half = 1002;
  reg.ln_density.mid_m = 2001;
  reg.ln_density.inv_half = 2002;
  for (int k = 0; k <= atmosphere::kMaxDegree; ++k) {
    reg.temperature_K.c[k] = k <= s.temperature_degree ? 1100 + k : 0;
    reg.ln_density.c[k] = k <= s.density_degree ? 2100 + k : 0;
  }
  reg.uses_inv_r = s.uses_inv_r;
  reg.inv_r = 3001;
  DragCoeffsT<double> d{4001, 4002};
  ThrustCoeffsT<double> th;
  double code = 5001;
  for (double* v : {&th.thrust_N, &th.mdot_kg_s, &th.u1, &th.u2, &th.u3, &th.p0, &th.p1, &th.p2,
                    &th.a0, &th.a1, &th.a2, &th.t_ref})
    *v = code++;
  std::vector<double> out;
  append_param_values<double>(out, reg, d, th);
  return out;
}

std::atomic<long> compiled_count{0}, fallback_count{0};

using Key = std::tuple<double, double, double, double, double, bool, bool, bool, int, bool, int,
                       int, bool>;

// Row arrays of the series that ended in this thread, by kernel, for the
// next ones. A flight makes a series per shape it meets, each with a zeroed
// array of about 50 KB (185 rows of 32); allocated and freed flight after
// flight, they sat at the top of the heap, which glibc gave back to the
// system after each flight and took again, page by page, in the next:
// 49,234 page faults in one `tsi_vs_rkf78 --quick`, TSI flights up to 1.6x
// slower, against 345 with the arrays handed on. An array is handed on only
// to a series of the same kernel, whose rows that are constant series are
// zero above order 0 in it as in a new one (no kernel writes them), and
// rows above the order a series computes are never read.
struct RowPool {
  std::vector<std::pair<const Prepared*, std::unique_ptr<double[]>>> free;
  ~RowPool();
};
thread_local bool row_pool_gone = false;  // trivially destructible: readable to the thread's end
thread_local RowPool row_pool;
RowPool::~RowPool() { row_pool_gone = true; }
constexpr size_t kMaxPooledArrays = 64;

// The 64-byte aligned rows inside an array of size * kStride + 8 doubles.
Rows aligned_rows(double* array) {
  const auto addr = reinterpret_cast<std::uintptr_t>(array);
  return reinterpret_cast<Rows>((addr + 63) & ~std::uintptr_t(63));
}

}  // namespace

CompiledSeries::CompiledSeries() = default;
CompiledSeries::~CompiledSeries() {
  if (row_pool_gone) return;
  for (auto& s : arrays_)
    if (row_pool.free.size() < kMaxPooledArrays) row_pool.free.push_back(std::move(s));
}

const Tape<double>& CompiledSeries::kernel_tape() const { return *prep_->tape; }
const Kernel& CompiledSeries::kernel() const { return *prep_->kernel; }

#ifdef MARSIM_ISA_VARIANT
long CompiledSeries::num_compiled() { return compiled_count; }
long CompiledSeries::num_fallbacks() { return fallback_count; }
#else
// The baseline's counts and every other ISA's copy's (isa_entry.h).
long CompiledSeries::num_compiled() { return compiled_count + isa_copies_num_compiled(); }
long CompiledSeries::num_fallbacks() { return fallback_count + isa_copies_num_fallbacks(); }
#endif

bool CompiledSeries::reset(const FlightModel& fm, const TapeShape& shape, const Tape<double>& tape,
                           int max_order) {
  const bool ok = bind(fm, shape, tape, max_order);
  ++(ok ? compiled_count : fallback_count);
  return ok;
}

bool CompiledSeries::bind(const FlightModel& fm, const TapeShape& shape, const Tape<double>& tape,
                          int max_order) {
  prep_ = nullptr;
  if (max_order > kMaxOrder) return false;
  const bool with_drag = fm.atmosphere != nullptr && fm.vehicle.drag;
  TapeShape padded;
  if (!padded_shape(shape, with_drag, &padded)) return false;

  // Prepared once per model and shape, for every flight of the process.
  static std::mutex mutex;
  static std::map<Key, std::unique_ptr<Prepared>> cache;
  const double gamma_r = with_drag ? fm.atmosphere->gamma * fm.atmosphere->gas_constant_J_kgK : 0.0;
  const Key key{fm.planet.mu_m3_s2, fm.planet.radius_m, fm.planet.omega_rad_s,
                fm.vehicle.reference_area_m2, gamma_r, with_drag, shape.engine_on,
                shape.engine_on && shape.mode == ThrustMode::kAttitude, shape.temperature_degree,
                shape.uses_inv_r, shape.density_degree, 0, shape.turning};
  const Prepared* prep;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto& slot = cache[key];
    if (!slot) {
      auto p = std::make_unique<Prepared>();
      p->tape = record_flight_tape<double>(fm, padded);
      p->kernel = find_kernel(tape_signature(*p->tape));
      if (p->kernel && p->kernel->num_nodes == p->tape->size() &&
          p->kernel->num_params == p->tape->num_params()) {
        for (const auto& nd : p->tape->nodes()) p->kc.push_back(nd.c);
        const auto run = tagged_params(shape, shape.temperature_degree, shape.density_degree);
        p->run_params = static_cast<int>(run.size());
        const auto ker = tagged_params(shape, padded.temperature_degree, padded.density_degree);
        for (double tag : ker) {
          int j = -1;
          for (size_t i = 0; i < run.size(); ++i)
            if (tag != 0 && run[i] == tag) j = static_cast<int>(i);
          p->param_of.push_back(j);
        }
        if (static_cast<int>(ker.size()) != p->tape->num_params()) p->kernel = nullptr;
      } else {
        p->kernel = nullptr;
      }
      slot = std::move(p);
    }
    prep = slot.get();
  }
  if (prep->kernel == nullptr || tape.num_params() != prep->run_params) return false;
  if (tape.num_outputs() != prep->tape->num_outputs()) return false;

  prep_ = prep;
  tape_ = &tape;
  // One zeroed array per kernel, kept: rows that are constant series stay
  // zero above order 0, so switching back and forth needs no clearing.
  Rows rows = nullptr;
  for (const auto& a : arrays_)
    if (a.first == prep) rows = aligned_rows(a.second.get());
  if (rows == nullptr) {
    std::unique_ptr<double[]> array;
    if (!row_pool_gone) {
      auto& pool = row_pool.free;
      for (size_t i = pool.size(); i-- > 0;)
        if (pool[i].first == prep) {
          array = std::move(pool[i].second);
          pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(i));
          break;
        }
    }
    if (!array) array.reset(new double[static_cast<size_t>(prep->tape->size()) * kStride + 8]());
    rows = aligned_rows(array.get());
    arrays_.emplace_back(prep, std::move(array));
  }
  rows_ = rows;
  prm_.assign(prep->param_of.size(), 0.0);
  inv_.assign(prep->kernel->num_inv + 1, 0.0);
  row_of_.assign(tape.size(), 0);
  for (int i = 0; i < tape.num_vars(); ++i) row_of_[i] = i;
  for (int j = 0; j < tape.num_outputs(); ++j) row_of_[tape.output(j)] = prep->tape->output(j);
  return true;
}

const double* CompiledSeries::kernel_constants() const { return prep_->kc.data(); }

void CompiledSeries::compute_with(const Kernel& k, double t0, const double* x0, int order) {
  if (k.signature != prep_->kernel->signature)
    throw std::logic_error("CompiledSeries: a kernel of another tape");
  if (static_cast<int>(inv_.size()) < k.num_inv) inv_.resize(k.num_inv);
  const auto& p = tape_->params();
  const int* map = prep_->param_of.data();
  for (size_t i = 0; i < prm_.size(); ++i) prm_[i] = map[i] < 0 ? 0.0 : p[map[i]];
  const int nv = tape_->num_vars();
  for (int v = 0; v < nv; ++v) rows_[v][0] = x0[v];
  k.sweep0(rows_, prep_->kc.data(), prm_.data(), inv_.data(), t0);
  for (int kk = 1; kk <= order; ++kk) k.sweep[kk](rows_, prep_->kc.data(), inv_.data());
}

namespace {
void compute_alone(CompiledSeries& s, double t0, const double* x0, int order) {
  s.compute_with(s.kernel(), t0, x0, order);
}
void compute_order0(CompiledSeries& s, double t0, const double* x0) { s.compute_with(s.kernel(), t0, x0, 0); }
}  // namespace

const SeriesOps& CompiledSeries::ops() {
#ifdef MARSIM_ISA_VARIANT
  static const SeriesOps here{MARSIM_ISA_VARIANT_NAME, &compute_alone, &compute_order0};
#else
  static const SeriesOps here{"baseline", &compute_alone, &compute_order0};
#endif
  return here;
}

}  // namespace marsim::taylor::compiled
