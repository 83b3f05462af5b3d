// marsim-sweep: a sweep file's cases (docs/sweeps.md) flown in this process
// on every core, one CSV row per case in case order; --resume continues an
// interrupted sweep. Under mpirun (when built with MPI) the cases are
// spread over the ranks and rank 0 writes the same file.
#include <boost/program_options.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "exit_codes.h"
#include "marsim/version.h"
#include "sim/ensemble/ensemble.h"
#include "sim/isa/isa.h"
#include "study/engine.h"
#include "study/inputs.h"
#include "study/sweep_file.h"
#ifdef MARSIM_HAVE_MPI
#include "study/mpi_sweep.h"
#endif

namespace po = boost::program_options;
using namespace marsim;
using namespace marsim::study;

namespace {

void on_signal(int) {
  if (g_stop_requested.exchange(true)) _exit(exit_code::kInterrupted);  // the second: now
  const char msg[] = "\nmarsim-sweep: interrupted: finishing the running cases (again to stop now)\n";
  (void)!write(2, msg, sizeof msg - 1);
}

bool under_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

struct SweepArgs {
  std::string sweep_path, out_path, timing, isa;
  SweepOptions opt;
  int repeats = 3, rounds = 9, thin_to = 0;
  double wall_limit_s = -1;
  bool list = false, check = false, strict = false;
};

// The command line into a; returns an exit code, or -1 to run.
int parse_options(int argc, char** argv, SweepArgs& a) {
  po::options_description opts("marsim-sweep SWEEP_FILE [options]");
  opts.add_options()
      ("help,h", "this help")
      ("version", "print the version")
      ("sweep", po::value(&a.sweep_path), "sweep file (INI, docs/sweeps.md)")
      ("out,o", po::value(&a.out_path), "result CSV (default: the sweep file's name with .csv, here)")
      ("workers", po::value(&a.opt.workers), "threads (default: every core)")
      ("isa", po::value(&a.isa), "instruction set the cases fly in: auto|baseline|x86-64-v3|x86-64-v4 (overrides [integrator] isa)")
      ("lanes", po::value(&a.opt.lanes), "flights at once in each thread, in the lanes of vector registers (rows the "
                                         "same as flown one at a time; default 1)")
      ("resume", "continue the CSV: run only the cases it does not hold")
      ("timing", po::value(&a.timing), "interleaved: every flight timed round-robin over the cases, --rounds a "
                                        "repeat, --repeats repeats (columns cpu_s_min, cpu_s_spread); serial: one "
                                        "case at a time, best of --repeats runs")
      ("repeats", po::value(&a.repeats), "--timing: runs of each case (serial) or repeats of the rounds (default 3)")
      ("rounds", po::value(&a.rounds), "--timing interleaved: rounds a repeat, the minimum kept (default 9)")
      ("case-wall-limit", po::value(&a.wall_limit_s), "seconds a case may take (overrides [sweep] case_wall_limit_s; 0: none)")
      ("thin", po::value(&a.thin_to), "keep N values of every axis and of the tolerances (a quick look)")
      ("no-progress", "no progress line on stderr")
      ("strict", "exit 3 when any case ended otherwise than planned")
      ("list", "print the number of points and cases and exit")
      ("check", "only read and check the sweep file and its scenario");
  po::positional_options_description pos;
  pos.add("sweep", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
    po::notify(vm);
    if (!a.timing.empty() && a.timing != "serial" && a.timing != "interleaved")
      throw po::error("--timing: '" + a.timing + "' is neither 'interleaved' nor 'serial'");
    if (a.repeats < 1) throw po::error("--repeats must be at least 1");
    if (a.rounds < 1) throw po::error("--rounds must be at least 1");
    if (a.opt.workers < 0) throw po::error("--workers must be at least 1 (0: every core)");
    if (const std::string why = vm.count("isa") ? isa::option_error(a.isa) : ""; !why.empty()) throw po::error(why);
    if (a.opt.lanes < 1) throw po::error("--lanes must be at least 1");
  } catch (const po::error& e) {
    std::fprintf(stderr, "marsim-sweep: %s\n", e.what());
    return exit_code::kBadInput;
  }
  if (vm.count("help") || a.sweep_path.empty()) {
    std::cout << opts << "\n";
    return vm.count("help") ? exit_code::kOk : exit_code::kBadInput;
  }
  a.opt.resume = vm.count("resume") > 0;
  a.opt.progress = vm.count("no-progress") == 0;
  if (a.timing == "serial") a.opt.timing_repeats = a.repeats;
  a.opt.interleaved = a.timing == "interleaved";
  a.opt.timing_rounds = a.rounds;
  a.opt.interleaved_repeats = a.repeats;
  if (a.out_path.empty()) a.out_path = std::filesystem::path(a.sweep_path).stem().string() + ".csv";
  a.list = vm.count("list") > 0;
  a.check = vm.count("check") > 0;
  a.strict = vm.count("strict") > 0;
  return -1;
}

// --lanes N > 1 where this build has lane kernels for the cases' ISA
// (sim/ensemble: x86-64-v3); else std::invalid_argument, saying so.
void check_lanes(const SweepSpec& sp, int lanes) {
  const std::string isa = sweep_isa(sp);
  if (lanes <= 1 || ensemble::has_lanes(isa)) return;
  std::string built;
  for (const std::string& l : ensemble::lane_isas()) built += (built.empty() ? "" : ", ") + l;
  throw std::invalid_argument("--lanes " + std::to_string(lanes) + ": no lane kernels for the cases' instruction set " +
                              isa + " ([integrator] isa, --isa) in this build (lane kernels: " +
                              (built.empty() ? "none" : built) + "; docs/sweeps.md, \"Ensemble mode\"); use --lanes 1" +
                              (built.empty() ? std::string() : " or --isa " + ensemble::lane_isas().front()));
}

// Reads and checks the sweep file (--list: counts it) and makes the result
// file's head; returns an exit code, or -1 to run.
int read_sweep(const SweepArgs& a, SweepSpec& sp, FileHead& head) {
  try {
    sp = parse_sweep_file(a.sweep_path);
    if (!a.isa.empty()) {  // after the file's [set] lines: it wins
      sp.sets.push_back("integrator.isa=" + a.isa);
      sp.set_origins.push_back("--isa");
    }
    sp.timing_columns = a.opt.interleaved;
    if (a.thin_to > 0) thin(&sp, a.thin_to);
    if (a.wall_limit_s >= 0) sp.case_wall_limit_s = a.wall_limit_s;
    if (a.list) {
      std::printf("%ld points, %ld cases\n", num_points(sp), num_cases(sp));
      return exit_code::kOk;
    }
    check_sweep(sp);
    check_lanes(sp, a.opt.lanes);
    if (!a.check) fly_nominal(&sp);  // every rank: each row's d_propellant_kg
    head = result_file_head(sp, record_inputs(sp, kVersion));
  } catch (const std::exception& e) {  // a ConfigError, or a file system's error about a path
    std::fprintf(stderr, "marsim-sweep: %s\n", e.what());
    return exit_code::kBadInput;
  }
  return -1;
}

// Flies the cases into the CSV (over the MPI ranks under mpirun) and says
// how they ended; returns the exit code.
int run_sweep(const SweepArgs& a, const SweepSpec& sp, const FileHead& head) {
  try {
    SweepTotals tot;
#ifdef MARSIM_HAVE_MPI
    if (under_mpirun()) {
      if (a.opt.interleaved) {
        std::fprintf(stderr, "marsim-sweep: --timing interleaved runs on one machine, not under mpirun\n");
        return exit_code::kBadInput;
      }
      const int rc = run_mpi(sp, a.out_path, head, a.opt, &tot);
      if (rc >= 0) return rc;  // a worker rank
    } else
#endif
    {
      if (under_mpirun())
        std::fprintf(stderr, "marsim-sweep: built without MPI: every rank would run the whole sweep; run it once\n");
      CsvFile out(a.out_path, head, a.opt.resume);
      tot = run_local(sp, out, a.opt);
      out.close();
    }
    std::fprintf(stderr, "marsim-sweep: %ld cases (%ld already in %s), %ld run, %ld ended otherwise than planned\n",
                 tot.cases, tot.resumed, a.out_path.c_str(), tot.run, tot.failed);
    if (tot.interrupted) return exit_code::kInterrupted;
    if (a.strict && tot.failed > 0) return exit_code::kOffPlan;
    return exit_code::kOk;
  } catch (const IoError& e) {
    std::fprintf(stderr, "marsim-sweep: %s\n", e.what());
    return exit_code::kIo;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-sweep: %s\n", e.what());
    return exit_code::kBadInput;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-sweep")) {  // and the instruction set a run would use
    std::printf("%s\n", isa::version_line().c_str());
    return exit_code::kOk;
  }
  SweepArgs a;
  if (int rc = parse_options(argc, argv, a); rc >= 0) return rc;
  SweepSpec sp;
  FileHead head;
  if (int rc = read_sweep(a, sp, head); rc >= 0) return rc;
  if (a.check) return exit_code::kOk;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  return run_sweep(a, sp, head);
}
