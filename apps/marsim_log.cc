// marsim-log: reads a run's event log.
//   marsim-log check RUN.lcmlog [--key FILE]
//       decodes every message, checks that the frames are all there, and
//       rebuilds the trajectory between frames from the Taylor telemetry
//       (dense output): each step must start where the one before ended and
//       the last step of a frame must end on the next frame's logged state.
//       With --key, every message must carry its MAC under the run's key.
//   marsim-log taylor RUN.lcmlog
//       prints, per Taylor step and order k, the largest |c_k| h^k (CSV).
//   marsim-log compare-replay RUN.lcmlog [--lcm-url URL] [--timeout S]
//       listens for a replaying guidance computer's MARSIM_COMMAND_REPLAY and
//       compares each command with the logged one of the same frame.
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "logger/log_tools.h"
#include "exit_codes.h"
#include "marsim/version.h"
#include "apps/options/tool_options.h"

using namespace marsim;

namespace {

constexpr const char* kUsage =
    "usage: marsim-log check RUN.lcmlog [--key FILE]\n"
    "       marsim-log taylor RUN.lcmlog\n"
    "       marsim-log compare-replay RUN.lcmlog [--lcm-url URL] [--timeout S]\n"
    "  check           decodes every message, checks every frame is there and that the Taylor\n"
    "                  telemetry chains from frame state to frame state (dense output);\n"
    "                  --key FILE: and that every message carries its MAC under the run's key\n"
    "                  (a forged or foreign one fails the check, named)\n"
    "  taylor          per Taylor step and order k, the largest |c_k| h^k (CSV)\n"
    "  compare-replay  compares a replaying guidance computer's MARSIM_COMMAND_REPLAY with\n"
    "                  the logged commands, frame by frame\n"
    "  --help, --version\n";

// The options after MODE RUN.lcmlog through Boost.Program_options, each
// mode its own; -1 to go on, else the exit code (2, said).
int parse_mode_options(int argc, char** argv, const std::string& mode, std::string& key_file, std::string& url,
                       double& timeout_s) {
  namespace po = boost::program_options;
  po::options_description opts;
  std::vector<std::string> rest;
  opts.add_options()("args", po::value(&rest));
  if (mode == "check") opts.add_options()("key", po::value(&key_file));
  if (mode == "compare-replay") opts.add_options()("lcm-url", po::value(&url))("timeout", po::value(&timeout_s));
  po::positional_options_description pos;
  pos.add("args", -1);
  po::variables_map vm;
  const std::string program = "marsim-log " + mode;
  if (int rc = tools::parse_tool_options(argc, argv, 3, program, opts, pos, vm); rc >= 0) return rc;
  if (!rest.empty()) {
    std::fprintf(stderr, "%s: unknown argument %s (one log a run)\n", program.c_str(), rest.front().c_str());
    return exit_code::kBadInput;
  }
  if (vm.count("key") && key_file.empty()) {
    std::fprintf(stderr, "%s: --key needs a file\n", program.c_str());
    return exit_code::kBadInput;
  }
  if (!(timeout_s > 0) || !std::isfinite(timeout_s)) {
    std::fprintf(stderr, "%s: --timeout must be a finite number > 0 [s]\n", program.c_str());
    return exit_code::kBadInput;
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-log")) return 0;
  if (answer_help(argc, argv, kUsage)) return 0;
  if (argc < 3) {
    std::fputs(kUsage, stderr);
    return exit_code::kBadInput;
  }
  const std::string mode = argv[1], path = argv[2];
  if (mode != "check" && mode != "taylor" && mode != "compare-replay") {
    std::fprintf(stderr, "marsim-log: unknown mode %s (check, taylor, compare-replay; --help)\n", mode.c_str());
    return exit_code::kBadInput;
  }
  std::string key_file, url;
  double timeout_s = 10;
  if (int rc = parse_mode_options(argc, argv, mode, key_file, url, timeout_s); rc >= 0) return rc;
  if (mode == "check") return logger::check_log(path, key_file);
  if (mode == "taylor") return logger::taylor_sizes(path);
  return logger::compare_replay(path, url, timeout_s);
}
