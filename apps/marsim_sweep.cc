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
#include <string>
#include <unistd.h>

#include "exit_codes.h"
#include "marsim/version.h"
#include "study/engine.h"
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

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-sweep")) return exit_code::kOk;
  std::string sweep_path, out_path, timing;
  SweepOptions opt;
  int repeats = 3, thin_to = 0;
  double wall_limit_s = -1;
  po::options_description opts("marsim-sweep SWEEP_FILE [options]");
  opts.add_options()
      ("help,h", "this help")
      ("version", "print the version")
      ("sweep", po::value(&sweep_path), "sweep file (INI, docs/sweeps.md)")
      ("out,o", po::value(&out_path), "result CSV (default: the sweep file's name with .csv, here)")
      ("workers", po::value(&opt.workers), "threads (default: every core)")
      ("resume", "continue the CSV: run only the cases it does not hold")
      ("timing", po::value(&timing), "serial: one case at a time, best of --repeats (for timing columns)")
      ("repeats", po::value(&repeats), "--timing serial: runs of each case (default 3)")
      ("case-wall-limit", po::value(&wall_limit_s), "seconds a case may take (overrides [sweep] case_wall_limit_s; 0: none)")
      ("thin", po::value(&thin_to), "keep N values of every axis and of the tolerances (a quick look)")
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
    if (!timing.empty() && timing != "serial") throw po::error("--timing: '" + timing + "' is not 'serial'");
    if (repeats < 1) throw po::error("--repeats must be at least 1");
    if (opt.workers < 0) throw po::error("--workers must be at least 1 (0: every core)");
  } catch (const po::error& e) {
    std::fprintf(stderr, "marsim-sweep: %s\n", e.what());
    return exit_code::kBadInput;
  }
  if (vm.count("help") || sweep_path.empty()) {
    std::cout << opts << "\n";
    return vm.count("help") ? exit_code::kOk : exit_code::kBadInput;
  }
  opt.resume = vm.count("resume") > 0;
  opt.progress = vm.count("no-progress") == 0;
  if (timing == "serial") opt.timing_repeats = repeats;
  if (out_path.empty()) out_path = std::filesystem::path(sweep_path).stem().string() + ".csv";

  SweepSpec sp;
  FileHead head;
  try {
    sp = parse_sweep_file(sweep_path);
    if (thin_to > 0) thin(&sp, thin_to);
    if (wall_limit_s >= 0) sp.case_wall_limit_s = wall_limit_s;
    if (vm.count("list")) {
      std::printf("%ld points, %ld cases\n", num_points(sp), num_cases(sp));
      return exit_code::kOk;
    }
    check_sweep(sp);
    head = result_file_head(sp, record_inputs(sp, kVersion));
  } catch (const std::exception& e) {  // a ConfigError, or a file system's error about a path
    std::fprintf(stderr, "marsim-sweep: %s\n", e.what());
    return exit_code::kBadInput;
  }
  if (vm.count("check")) return exit_code::kOk;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  try {
    SweepTotals tot;
#ifdef MARSIM_HAVE_MPI
    if (under_mpirun()) {
      const int rc = run_mpi(sp, out_path, head, opt, &tot);
      if (rc >= 0) return rc;  // a worker rank
    } else
#endif
    {
      if (under_mpirun())
        std::fprintf(stderr, "marsim-sweep: built without MPI: every rank would run the whole sweep; run it once\n");
      CsvFile out(out_path, head, opt.resume);
      tot = run_local(sp, out, opt);
      out.close();
    }
    std::fprintf(stderr, "marsim-sweep: %ld cases (%ld already in %s), %ld run, %ld ended otherwise than planned\n",
                 tot.cases, tot.resumed, out_path.c_str(), tot.run, tot.failed);
    if (tot.interrupted) return exit_code::kInterrupted;
    if (vm.count("strict") && tot.failed > 0) return exit_code::kOffPlan;
    return exit_code::kOk;
  } catch (const IoError& e) {
    std::fprintf(stderr, "marsim-sweep: %s\n", e.what());
    return exit_code::kIo;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-sweep: %s\n", e.what());
    return exit_code::kBadInput;
  }
}
