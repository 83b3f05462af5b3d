#include "sim/ensemble/ensemble.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "sim/ensemble/fiber.h"
#include "sim/propagators/compiled/flight_series.h"
#include "sim/taylor/compiled/lane_kernel.h"

namespace marsim::ensemble {

namespace {

using taylor::compiled::CompiledSeries;
using taylor::compiled::kStride;
using taylor::compiled::Rows;
using taylor::compiled::lanes::kLanes;
using taylor::compiled::lanes::Lane;
using taylor::compiled::lanes::LaneKernel;
using taylor::compiled::lanes::LaneRows;

const LaneKernel* lane_kernel_for(std::uint64_t signature) {
  static const std::unordered_map<std::uint64_t, const LaneKernel*> by_signature = [] {
    std::unordered_map<std::uint64_t, const LaneKernel*> m;
    for (int i = 0; i < taylor::compiled::lanes::num_kernels(); ++i)
      m.emplace(taylor::compiled::lanes::kernel(i).signature, &taylor::compiled::lanes::kernel(i));
    return m;
  }();
  const auto it = by_signature.find(signature);
  return it == by_signature.end() ? nullptr : it->second;
}

// A series waiting for its coefficients.
struct Request {
  CompiledSeries* series = nullptr;
  double t0 = 0;
  const double* x0 = nullptr;
  int order = 0;
  int waited = 0;  // rounds it was passed over
  bool pending = false;
};

// One lane kernel's arrays: the rows of every lane (zeroed once: rows that
// are constant series stay zero above order 0, as in a scalar array), each
// lane's constants and reciprocals, and the rows the flight reads back (the
// state and the outputs).
struct LaneArrays {
  explicit LaneArrays(const LaneKernel& k, const CompiledSeries& s)
      : storage(new Lane[static_cast<std::size_t>(k.num_nodes) * kStride]()),
        kc(static_cast<std::size_t>(k.num_nodes)), inv(static_cast<std::size_t>(k.num_inv) + 1) {
    rows = reinterpret_cast<LaneRows>(storage.get());
    const auto& tape = s.kernel_tape();
    for (int v = 0; v < tape.num_vars(); ++v) read_rows.push_back(v);
    for (int j = 0; j < tape.num_outputs(); ++j) read_rows.push_back(tape.output(j));
    std::sort(read_rows.begin(), read_rows.end());
    read_rows.erase(std::unique(read_rows.begin(), read_rows.end()), read_rows.end());
  }
  std::unique_ptr<Lane[]> storage;
  LaneRows rows;
  std::vector<Lane> kc, inv;
  const double* kc_of[kLanes] = {};  // whose constants each lane holds
  std::vector<int> read_rows;
};

class Scheduler final : public taylor::compiled::SeriesScheduler {
 public:
  Scheduler(int num_fibers, int max_wait, LaneStats* stats)
      : requests_(static_cast<std::size_t>(num_fibers)), max_wait_(max_wait), stats_(stats) {
    for (int i = 0; i < num_fibers; ++i) fibers_.push_back(std::make_unique<Fiber>());
  }

  void compute(CompiledSeries& s, double t0, const double* x0, int order) override {
    if (!in_fiber_) return s.compute_with(s.kernel(), t0, x0, order);  // the scheduler's own side
    requests_[current_] = {&s, t0, x0, order, 0, true};
    fibers_[current_]->suspend();
  }

  // Runs the jobs; the first exception a job threw, or null.
  std::exception_ptr run(const NextJob& next);

 private:
  void resume(int i);
  void refill(int i, const NextJob& next);
  void sweep_round();
  void sweep_lanes(const int* ids, int n, const LaneKernel& lk);
  const LaneKernel* lane_kernel_of(const taylor::compiled::Kernel& k) {
    auto it = lane_of_.find(&k);
    if (it == lane_of_.end()) it = lane_of_.emplace(&k, lane_kernel_for(k.signature)).first;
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
    const LaneKernel* lk = lane_kernel_of(r.series->kernel());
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
          r.series->compute_with(r.series->kernel(), r.t0, r.x0, r.order);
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
    r.series->compute_order0(r.t0, r.x0);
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
  for (int k = 1; k <= order; ++k) lk.sweep[k](a.rows, a.kc.data(), a.inv.data());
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
