#include "sim/ensemble/ensemble.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/ensemble/fiber.h"
#include "sim/propagators/compiled/flight_series.h"
#include "sim/taylor/compiled/lane_kernel.h"

// The lane kernels' copies this build has (CMakeLists.txt: one per ISA in
// its lane_isas, each defining its entry, lane_entry.cc).
extern "C" {
#ifdef MARSIM_HAVE_ISA_x86_64_v3
const marsim::taylor::compiled::lanes::LaneTable* marsim_lane_entry_x86_64_v3();
#endif
}

namespace marsim::ensemble {

namespace {

using taylor::compiled::CompiledSeries, taylor::compiled::SeriesOps, taylor::compiled::kStride, taylor::compiled::Rows;
using namespace taylor::compiled::lanes;  // Lane, LaneRows, LaneKernel, LaneTable, kLanes

const std::vector<const LaneTable*>& lane_tables() {
  static const std::vector<const LaneTable*> tables = [] {
    std::vector<const LaneTable*> t;
#ifdef MARSIM_HAVE_ISA_x86_64_v3
    t.push_back(marsim_lane_entry_x86_64_v3());
#endif
    return t;
  }();
  return tables;
}

// The lane kernel of a scalar kernel's signature among the lane kernels
// compiled for `isa` (the instruction set of the copy that flies the
// series: its arithmetic, contracted as the scalar kernel's); null if none.
const LaneKernel* lane_kernel_for(std::uint64_t signature, const char* isa) {
  for (const LaneTable* t : lane_tables()) {
    if (std::strcmp(t->isa, isa) != 0) continue;
    for (int i = 0; i < t->num_kernels(); ++i)
      if (t->kernel(i).signature == signature) return &t->kernel(i);
  }
  return nullptr;
}

// A series waiting for its coefficients.
struct Request {
  CompiledSeries* series = nullptr;
  const SeriesOps* ops = nullptr;  // the sweeps of the copy (ISA) that flies it
  double t0 = 0;
  const double* x0 = nullptr;
  int order = 0;
  int waited = 0;  // rounds it was passed over
  bool pending = false;
};

// n lanes, zeroed, 64-byte aligned. Not new Lane[] nor std::vector<Lane>:
// compiled for the baseline, Lane is aligned to 16 bytes only (GCC's
// alignment of a 32-byte vector without AVX), and the lane kernels,
// compiled for x86-64-v3, load and store it with 32-byte aligned moves.
struct FreeLanes {
  void operator()(Lane* p) const { std::free(p); }
};
using LaneArray = std::unique_ptr<Lane[], FreeLanes>;
LaneArray lane_array(std::size_t n) {
  const std::size_t bytes = (n * sizeof(Lane) + 63) / 64 * 64;
  void* p = std::aligned_alloc(64, bytes);
  if (p == nullptr) throw std::bad_alloc();
  std::memset(p, 0, bytes);
  return LaneArray(static_cast<Lane*>(p));
}

// One lane kernel's arrays: the rows of every lane (zeroed once: rows that
// are constant series stay zero above order 0, as in a scalar array), each
// lane's constants and reciprocals, and the rows the flight reads back (the
// state and the outputs).
struct LaneArrays {
  explicit LaneArrays(const LaneKernel& k, const CompiledSeries& s)
      : storage(lane_array(static_cast<std::size_t>(k.num_nodes) * kStride)),
        kc(lane_array(static_cast<std::size_t>(k.num_nodes))),
        inv(lane_array(static_cast<std::size_t>(k.num_inv) + 1)) {
    rows = reinterpret_cast<LaneRows>(storage.get());
    const auto& tape = s.kernel_tape();
    for (int v = 0; v < tape.num_vars(); ++v) read_rows.push_back(v);
    for (int j = 0; j < tape.num_outputs(); ++j) read_rows.push_back(tape.output(j));
    std::sort(read_rows.begin(), read_rows.end());
    read_rows.erase(std::unique(read_rows.begin(), read_rows.end()), read_rows.end());
  }
  LaneArray storage;
  LaneRows rows;
  LaneArray kc, inv;
  const double* kc_of[kLanes] = {};  // whose constants each lane holds
  std::vector<int> read_rows;
};

class Scheduler final : public taylor::compiled::SeriesScheduler {
 public:
  Scheduler(int num_fibers, int max_wait, LaneStats* stats)
      : requests_(static_cast<std::size_t>(num_fibers)), max_wait_(max_wait), stats_(stats) {
    for (int i = 0; i < num_fibers; ++i) fibers_.push_back(std::make_unique<Fiber>());
  }

  void compute(CompiledSeries& s, const SeriesOps& ops, double t0, const double* x0, int order) override {
    if (!in_fiber_) return ops.compute_alone(s, t0, x0, order);  // the scheduler's own side
    requests_[current_] = {&s, &ops, t0, x0, order, 0, true};
    fibers_[current_]->suspend();
  }

  // Runs the jobs; the first exception a job threw, or null.
  std::exception_ptr run(const NextJob& next);

 private:
  void resume(int i);
  void refill(int i, const NextJob& next);
  void sweep_round();
  void sweep_lanes(const int* ids, int n, const LaneKernel& lk);
  // (Each copy has its own table of scalar kernels: a kernel's address
  // names its ISA too.)
  const LaneKernel* lane_kernel_of(const taylor::compiled::Kernel& k, const SeriesOps& ops) {
    auto it = lane_of_.find(&k);
    if (it == lane_of_.end()) it = lane_of_.emplace(&k, lane_kernel_for(k.signature, ops.isa)).first;
    return it->second;
  }
  struct Group {
    const LaneKernel* kernel;
    int order;
    std::vector<int> ids;
  };

  std::vector<std::unique_ptr<Fiber>> fibers_;
  std::vector<Request> requests_;
  std::map<const LaneKernel*, std::unique_ptr<LaneArrays>> arrays_;
  std::unordered_map<const taylor::compiled::Kernel*, const LaneKernel*> lane_of_;
  std::vector<Group> groups_;
  int current_ = 0;
  int max_wait_;
  LaneStats* stats_;
  bool more_ = true;
  bool in_fiber_ = false;
  std::exception_ptr error_;
};

void Scheduler::resume(int i) {
  current_ = i;
  in_fiber_ = true;
  fibers_[i]->resume();
  in_fiber_ = false;
  if (fibers_[i]->idle())
    if (std::exception_ptr e = fibers_[i]->take_error(); e && !error_) error_ = e;
}

void Scheduler::refill(int i, const NextJob& next) {
  while (fibers_[i]->idle() && more_ && !error_) {
    std::function<void()> job;
    if (!next(&job)) {
      more_ = false;
      break;
    }
    fibers_[i]->start(std::move(job));
    ++stats_->jobs;
    resume(i);
  }
}

std::exception_ptr Scheduler::run(const NextJob& next) {
  for (int i = 0; i < static_cast<int>(fibers_.size()); ++i) refill(i, next);
  std::vector<int> served;
  for (;;) {
    served.clear();
    for (int i = 0; i < static_cast<int>(requests_.size()); ++i)
      if (requests_[i].pending) served.push_back(i);
    if (served.empty()) break;
    sweep_round();
    for (int i : served)
      if (!requests_[i].pending) {
        resume(i);
        refill(i, next);
      }
  }
  return error_;
}

// Groups the waiting series by lane kernel and order; sweeps the largest
// groups and those that waited max_wait rounds, a lone series by its scalar
// kernel; the others wait a round for partners.
void Scheduler::sweep_round() {
  groups_.clear();
  for (int i = 0; i < static_cast<int>(requests_.size()); ++i) {
    Request& r = requests_[i];
    if (!r.pending) continue;
    const LaneKernel* lk = lane_kernel_of(r.series->kernel(), *r.ops);
    if (lk != nullptr && lk->sweep[r.order] == nullptr) lk = nullptr;
    auto g = std::find_if(groups_.begin(), groups_.end(),
                          [&](const Group& x) { return x.kernel == lk && x.order == r.order; });
    if (g == groups_.end()) g = groups_.insert(groups_.end(), Group{lk, r.order, {}});
    g->ids.push_back(i);
  }
  std::size_t largest = 0;
  for (const Group& g : groups_)
    if (g.kernel != nullptr) largest = std::max(largest, g.ids.size());
  for (const Group& g : groups_) {
    bool now = g.kernel == nullptr || g.ids.size() == largest || max_wait_ == 0;
    for (int i : g.ids) now = now || requests_[i].waited >= max_wait_;
    if (!now) {
      for (int i : g.ids) ++requests_[i].waited;
      continue;
    }
    for (std::size_t at = 0; at < g.ids.size(); at += kLanes) {
      const std::size_t n = std::min(g.ids.size() - at, static_cast<std::size_t>(kLanes));
      const int* ids = g.ids.data() + at;
      if (n == 1 || g.kernel == nullptr) {
        for (std::size_t j = 0; j < n; ++j) {
          const Request& r = requests_[ids[j]];
          r.ops->compute_alone(*r.series, r.t0, r.x0, r.order);
          ++stats_->scalar_sweeps;
        }
      } else {
        sweep_lanes(ids, static_cast<int>(n), *g.kernel);
      }
      for (std::size_t j = 0; j < n; ++j) requests_[ids[j]].pending = false;
    }
  }
}

// Order 0 of each series by its scalar kernel, gathered into the lanes
// (lanes beyond the group repeat its last series); orders 1 to the order
// by the lane kernel; the rows the flights read scattered back.
void Scheduler::sweep_lanes(const int* ids, int n, const LaneKernel& lk) {
  const Request& first = requests_[ids[0]];
  auto& slot = arrays_[&lk];
  if (!slot) slot = std::make_unique<LaneArrays>(lk, *first.series);
  LaneArrays& a = *slot;
  const int order = first.order;
  for (int l = 0; l < n; ++l) {
    const Request& r = requests_[ids[l]];
    r.ops->compute_order0(*r.series, r.t0, r.x0);
  }
  for (int l = 0; l < kLanes; ++l) {
    const CompiledSeries& s = *requests_[ids[std::min(l, n - 1)]].series;
    const Rows rows = s.rows();
    for (int i = 0; i < lk.num_nodes; ++i) a.rows[i][0][l] = rows[i][0];
    if (a.kc_of[l] != s.kernel_constants()) {
      a.kc_of[l] = s.kernel_constants();
      for (int i = 0; i < lk.num_nodes; ++i) a.kc[i][l] = a.kc_of[l][i];
    }
    const double* inv = s.reciprocals();
    for (int i = 0; i < lk.num_inv; ++i) a.inv[i][l] = inv[i];
  }
  for (int k = 1; k <= order; ++k) lk.sweep[k](a.rows, a.kc.get(), a.inv.get());
  for (int l = 0; l < n; ++l) {
    const Rows rows = requests_[ids[l]].series->rows();
    for (int r : a.read_rows)
      for (int k = 1; k <= order; ++k) rows[r][k] = a.rows[r][k][l];
  }
  ++stats_->lane_groups;
  stats_->lanes_filled += n;
}

// The thread's scheduler for the run's length.
struct Installed {
  explicit Installed(taylor::compiled::SeriesScheduler* s) {
    if (taylor::compiled::thread_scheduler() != nullptr)
      throw std::logic_error("ensemble: run_in_lanes inside a job of run_in_lanes");
    taylor::compiled::set_thread_scheduler(s);
  }
  ~Installed() { taylor::compiled::set_thread_scheduler(nullptr); }
};

}  // namespace

int native_lanes() { return kLanes; }

std::vector<std::string> lane_isas() {
  std::vector<std::string> out;
  for (const LaneTable* t : lane_tables()) out.emplace_back(t->isa);
  return out;
}

bool has_lanes(const std::string& isa) {
  const std::vector<std::string> all = lane_isas();
  return std::find(all.begin(), all.end(), isa) != all.end();
}

void run_in_lanes(int num_lanes, const NextJob& next, LaneStats* stats, int max_wait) {
  if (num_lanes < 1) throw std::invalid_argument("ensemble: num_lanes must be at least 1");
  LaneStats local;
  LaneStats* st = stats ? stats : &local;
  if (num_lanes == 1) {
    for (std::function<void()> job; next(&job); job = nullptr) {
      ++st->jobs;
      job();
    }
    return;
  }
  Scheduler sched(num_lanes, max_wait, st);
  std::exception_ptr error;
  {
    Installed installed(&sched);
    error = sched.run(next);
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace marsim::ensemble
