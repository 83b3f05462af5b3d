#include "study/mpi_sweep.h"

#include <boost/mpi.hpp>
#include <boost/serialization/string.hpp>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <sstream>

#include "sim/ensemble/ensemble.h"

namespace marsim::study {
namespace {

namespace mpi = boost::mpi;

enum Tag { kResult = 1, kAssign = 2 };
constexpr char kSep = '\x1f';  // unit separator: never in a CSV row

// A finished case as one string (index, ok, ended_by, wall_s, row); the
// empty string asks for the first case.
std::string encode(const CaseRow& r) {
  std::ostringstream o;
  o << r.index << kSep << (r.ok ? 1 : 0) << kSep << r.ended_by << kSep << r.wall_s << kSep << r.csv;
  return o.str();
}

CaseRow decode(const std::string& s) {
  CaseRow r;
  std::size_t a = s.find(kSep), b = s.find(kSep, a + 1), c = s.find(kSep, b + 1), d = s.find(kSep, c + 1);
  r.index = std::stol(s.substr(0, a));
  r.ok = s.substr(a + 1, b - a - 1) == "1";
  r.ended_by = s.substr(b + 1, c - b - 1);
  r.wall_s = std::stod(s.substr(c + 1, d - c - 1));
  r.csv = s.substr(d + 1);
  return r;
}

void coordinate(const mpi::communicator& world, const SweepSpec& sp, CsvFile& out, const SweepOptions& opt,
                SweepTotals* tot) {
  tot->cases = num_cases(sp);
  tot->resumed = out.rows_present();
  const long first = tot->resumed, end = tot->cases;
  OrderedRows rows(first);
  Progress progress(end, first, opt.progress);
  long next = first;
  // Every rank asks for up to --lanes cases at a time (work()), each lane
  // ending with its own "no more" (every rank has the same options).
  long active = static_cast<long>(world.size() - 1) * lanes_of(opt);
  while (active > 0) {
    std::string msg;
    const mpi::status st = world.recv(mpi::any_source, kResult, msg);
    if (!msg.empty()) rows.put(decode(msg));
    long assign = -1;
    if (!g_stop_requested.load() && next < end) assign = next++;
    world.send(st.source(), kAssign, assign);
    if (assign < 0) --active;
    rows.write_ready(out, std::chrono::milliseconds(0), &tot->failed);
    progress.update(rows.next(), tot->failed);
  }
  rows.write_ready(out, std::chrono::milliseconds(0), &tot->failed);
  progress.update(rows.next(), tot->failed, true);
  tot->run = rows.next() - first;
  tot->interrupted = rows.next() < end;
}

// A worker rank: its lanes (one unless --lanes) each ask rank 0 for a case
// (sending the last one's row with the request), fly it, and ask again,
// until told "no more". Rank 0 answers every lane's last request with "no
// more": a lane that got no case asks once too, and the answers still owed
// after the last case are taken before leaving.
void work(const mpi::communicator& world, const SweepSpec& sp, const SweepOptions& opt) {
  ReferenceCache refs;
  AtmosphereCache atm;
  const int lanes = lanes_of(opt);
  long owed = 0;       // requests sent, not yet answered
  int first_asks = 0;  // lanes that asked for their first case
  auto ask_first = [&] {
    world.send(0, kResult, std::string());  // empty: the first request
    ++owed;
    ++first_asks;
  };
  ensemble::run_in_lanes(lanes, [&](std::function<void()>* job) {
    if (owed == 0) ask_first();  // else the lane's last row asked
    long i = -1;
    world.recv(0, kAssign, i);
    --owed;
    if (i < 0) return false;
    *job = [&, i] {
      const Case c = case_at(sp, i);
      world.send(0, kResult, encode(opt.timing_repeats > 0 ? run_case_timed(sp, c, &refs, &atm, opt.timing_repeats)
                                                           : run_case(sp, c, &refs, &atm)));
      ++owed;
    };
    return true;
  });
  while (first_asks < lanes) ask_first();
  for (long i = -1; owed > 0; --owed) world.recv(0, kAssign, i);
}

}  // namespace

int run_mpi(const SweepSpec& sp, const std::string& out_path, const FileHead& head, const SweepOptions& opt,
            SweepTotals* tot) {
  mpi::environment env;
  mpi::communicator world;
  if (world.size() == 1) {
    CsvFile out(out_path, head, opt.resume);
    *tot = run_local(sp, out, opt);
    out.close();
    return -1;
  }
  if (world.rank() == 0) {
    // A file error on rank 0 must still release the workers.
    try {
      CsvFile out(out_path, head, opt.resume);
      coordinate(world, sp, out, opt, tot);
      out.close();
    } catch (const IoError& e) {
      std::fprintf(stderr, "marsim-sweep: %s\n", e.what());
      world.abort(5);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "marsim-sweep: %s\n", e.what());
      world.abort(2);
    }
    return -1;
  }
  work(world, sp, opt);
  return 0;
}

}  // namespace marsim::study
