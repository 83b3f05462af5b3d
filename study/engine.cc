#include "study/engine.h"

#include <cmath>
#include <cstdio>
#include <thread>
#include <unistd.h>
#include <vector>

#include "bench/timing/timing_protocol.h"
#include "guidance/fly.h"
#include "sim/ensemble/ensemble.h"
#include "sim/text/number_text.h"

namespace marsim::study {

std::atomic<bool> g_stop_requested{false};

void OrderedRows::put(CaseRow row) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const long i = row.index;
    rows_.emplace(i, std::move(row));
  }
  cv_.notify_all();
}

long OrderedRows::write_ready(CsvFile& out, std::chrono::milliseconds wait, long* failed) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, wait, [&] { return rows_.count(next_) > 0; });
  long n = 0;
  for (auto it = rows_.find(next_); it != rows_.end(); it = rows_.find(next_)) {
    CaseRow row = std::move(it->second);
    rows_.erase(it);
    lock.unlock();
    out.write_row(row.csv);  // only this thread writes; others may put meanwhile
    if (!row.ok && failed) ++*failed;
    lock.lock();
    ++next_;
    ++n;
  }
  return n;
}

Progress::Progress(long total, long first, bool enabled)
    : total_(total), first_(first), enabled_(enabled), tty_(isatty(2) != 0),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(long done, long failed, bool final) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (!final && since_last < (tty_ ? 0.5 : 10.0)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const long ran = done - first_;
  const double rate = elapsed > 0 ? ran / elapsed : 0.0;
  const double left = rate > 0 ? (total_ - done) / rate : NAN;
  const int width = 30;
  const int filled = total_ > 0 ? static_cast<int>(width * done / total_) : width;
  std::string bar(filled, '#');
  bar.resize(width, '.');
  char eta[32] = "?";
  if (std::isfinite(left)) std::snprintf(eta, sizeof eta, "%ldm%02lds", static_cast<long>(left) / 60, static_cast<long>(left) % 60);
  std::fprintf(stderr, "%s[%s] %ld/%ld done, %ld failed, %.2f cases/s, %s left%s", tty_ ? "\r" : "", bar.c_str(),
               done, total_, failed, rate, eta, (tty_ && !final) ? "" : "\n");
  std::fflush(stderr);
}

std::string csv_header(const SweepSpec& sp) {
  std::string h;
  for (const auto& c : csv_columns(sp)) h += (h.empty() ? "" : ",") + csv_field(c);
  return h;
}

namespace {

std::string column_differs(const std::string& column, const std::string& found, const std::string& expected) {
  if (found == expected) return "";
  return column + " is '" + excerpt(found) + "', the sweep's is '" + expected + "'";
}

}  // namespace

namespace {

// Why `row` is not one sp writes as case `index` ("" when it may be): its
// column count (against the sweep's columns), the index (against its case
// count), the case and point indices, axis values, sample and draws, method
// and tolerance (where the sweep sets them), and an ended_by.
std::string row_differs(const SweepSpec& sp, const std::vector<std::string>& columns, long cases, long index,
                           const std::string& row) {
  std::vector<std::string> f;
  if (!csv_split(row, &f)) return "not a CSV row marsim-sweep writes (quoting)";
  if (f.size() != columns.size())
    return std::to_string(f.size()) + " fields, the sweep's rows have " + std::to_string(columns.size());
  if (index >= cases) return "a row beyond the sweep's " + std::to_string(cases) + " cases";
  const Case c = case_at(sp, index);
  std::vector<std::string> expected{std::to_string(index), std::to_string(c.point)};
  expected.insert(expected.end(), c.values.begin(), c.values.end());
  if (sp.samples > 0) expected.push_back(std::to_string(c.sample));
  expected.insert(expected.end(), c.draws.begin(), c.draws.end());
  for (std::size_t k = 0; k < expected.size(); ++k)
    if (std::string why = column_differs(columns[k], f[k], expected[k]); !why.empty()) return "case " + std::to_string(index) + ": " + why;
  const std::size_t at = expected.size();  // method, tolerance, ended_by
  for (const auto& [k, value] : {std::pair<std::size_t, std::string>{at, c.method}, {at + 1, c.tolerance}})
    if (!value.empty())
      if (std::string why = column_differs(columns[k], f[k], value); !why.empty()) return "case " + std::to_string(index) + ": " + why;
  if (f[at + 2].empty()) return "case " + std::to_string(index) + ": no ended_by";
  return "";
}

}  // namespace

FileHead result_file_head(const SweepSpec& sp, const std::vector<Input>& inputs) {
  FileHead head;
  head.comments = input_lines(inputs);
  head.header = csv_header(sp);
  head.comments_differ = [inputs](const std::vector<std::string>& lines) { return changed_input(lines, inputs); };
  // A resume checks every kept row: the columns and the count once, not a row.
  head.row_differs = [&sp, columns = csv_columns(sp), cases = num_cases(sp)](long index, const std::string& row) {
    return row_differs(sp, columns, cases, index, row);
  };
  return head;
}

CaseRow run_case_timed(const SweepSpec& sp, const Case& c, ReferenceCache* refs, AtmosphereCache* atm,
                       int repeats) {
  CaseRow best = run_case(sp, c, refs, atm);
  // A case that did not end as planned (a wall limit) is not timed again.
  for (int k = 1; k < repeats && best.ok; ++k) {
    CaseRow r = run_case(sp, c, refs, atm);
    if (r.wall_s < best.wall_s) best = std::move(r);
  }
  return best;
}

std::vector<FlightTiming> time_interleaved(const std::vector<std::function<void()>>& flights, int rounds,
                                           int repeats) {
  std::vector<timing::Configuration> configs;
  for (std::size_t i = 0; i < flights.size(); ++i) configs.push_back({std::to_string(i), flights[i]});
  timing::ProtocolOptions po;
  po.rounds = rounds;
  po.repeats = repeats;
  const timing::ProtocolResult res = timing::run_protocol(configs, po);
  std::vector<FlightTiming> out;
  for (const auto& c : res.configs) out.push_back({c.best_s(), c.spread(), c.round_s});
  return out;
}

namespace {

// --timing interleaved: every case flown once, in order, for its row; then
// the flights of the cases that ended as planned timed together
// (time_interleaved); then the rows written with their timing columns
// (empty for a case not timed). A stop before the timing writes the rows
// flown so far without timing figures. A resumed run times the cases it
// runs among themselves (the kept rows keep the figures of their run).
SweepTotals run_interleaved(const SweepSpec& sp, CsvFile& out, const SweepOptions& opt) {
  SweepTotals tot;
  tot.cases = num_cases(sp);
  tot.resumed = out.rows_present();
  ReferenceCache refs;
  AtmosphereCache atm;
  std::vector<CaseRow> rows;
  std::vector<std::optional<FlightSetup>> setups;
  Progress progress(tot.cases, tot.resumed, opt.progress);
  for (long i = tot.resumed; i < tot.cases && !g_stop_requested.load(); ++i) {
    setups.emplace_back();
    rows.push_back(run_case(sp, case_at(sp, i), &refs, &atm, &setups.back()));
    if (!rows.back().ok) setups.back().reset();
    progress.update(i + 1, 0);
  }
  std::vector<std::function<void()>> flights;
  std::vector<long> timed;  // rows[k] of each flight
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (setups[k]) {
      flights.push_back([&s = *setups[k]] { guidance::fly_scenario(s); });
      timed.push_back(static_cast<long>(k));
    }
  std::vector<FlightTiming> t;
  if (!g_stop_requested.load()) t = time_interleaved(flights, opt.timing_rounds, opt.interleaved_repeats);
  std::vector<std::string> extra(rows.size(), ",,");
  for (std::size_t j = 0; j < t.size(); ++j) {
    extra[timed[j]] = "," + significant_text(t[j].min_s, 6) + "," + significant_text(t[j].spread, 6);  // cpu_s_min, cpu_s_spread
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    out.write_row(rows[k].csv + extra[k]);
    if (!rows[k].ok) ++tot.failed;
  }
  progress.update(tot.resumed + static_cast<long>(rows.size()), tot.failed, true);
  tot.run = static_cast<long>(rows.size());
  tot.interrupted = tot.resumed + tot.run < tot.cases;
  return tot;
}

}  // namespace

SweepTotals run_local(const SweepSpec& sp, CsvFile& out, const SweepOptions& opt) {
  if (opt.interleaved) return run_interleaved(sp, out, opt);
  SweepTotals tot;
  tot.cases = num_cases(sp);
  tot.resumed = out.rows_present();
  const long first = tot.resumed, end = tot.cases;
  int workers = opt.timing_repeats > 0 ? 1 : opt.workers;
  if (workers <= 0) workers = std::max(1u, std::thread::hardware_concurrency());
  workers = static_cast<int>(std::min<long>(workers, std::max(1L, end - first)));

  ReferenceCache refs;
  OrderedRows rows(first);
  // Cases are handed out in order under one lock, and a worker that took
  // one always finishes it: on a stop the finished cases are a prefix.
  std::mutex dispatch;
  long next = first;
  auto take = [&](long* i) {
    std::lock_guard<std::mutex> lock(dispatch);
    if (g_stop_requested.load() || next >= end) return false;
    *i = next++;
    return true;
  };
  std::vector<std::thread> pool;
  // A worker's lanes share its atmosphere cache: they run in its thread,
  // one at a time (each suspends only inside its Taylor steps).
  const int lanes = lanes_of(opt);
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      AtmosphereCache atm;  // one a worker: Grid::at is not thread-safe
      ensemble::run_in_lanes(lanes, [&](std::function<void()>* job) {
        long i;
        if (!take(&i)) return false;
        *job = [&, i] {
          const Case c = case_at(sp, i);
          rows.put(opt.timing_repeats > 0 ? run_case_timed(sp, c, &refs, &atm, opt.timing_repeats)
                                          : run_case(sp, c, &refs, &atm));
        };
        return true;
      });
    });
  Progress progress(end, first, opt.progress);
  std::exception_ptr io_error;
  try {
    for (;;) {
      rows.write_ready(out, std::chrono::milliseconds(200), &tot.failed);
      progress.update(rows.next(), tot.failed);
      long dispatched;
      {
        std::lock_guard<std::mutex> lock(dispatch);
        dispatched = next;
      }
      const bool no_more = g_stop_requested.load() || dispatched >= end;
      if (no_more && rows.next() >= dispatched) {
        // Every case taken is written, none will be taken: done.
        std::lock_guard<std::mutex> lock(dispatch);
        if (next == dispatched) break;
      }
    }
  } catch (...) {
    io_error = std::current_exception();
    g_stop_requested = true;
  }
  for (auto& t : pool) t.join();
  if (io_error) std::rethrow_exception(io_error);
  progress.update(rows.next(), tot.failed, true);
  tot.run = rows.next() - first;
  tot.interrupted = rows.next() < end;
  return tot;
}

}  // namespace marsim::study
