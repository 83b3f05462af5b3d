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
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "logger/log_tools.h"
#include "marsim/version.h"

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

}  // namespace

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-log")) return 0;
  if (answer_help(argc, argv, kUsage)) return 0;
  if (argc < 3) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string mode = argv[1], path = argv[2];
  if (mode == "check") {
    std::string key_file;
    for (int i = 3; i < argc; i += 2) {
      if (std::strcmp(argv[i], "--key") != 0 || i + 1 >= argc || !*argv[i + 1]) {
        std::fprintf(stderr, "marsim-log: check: unknown or incomplete argument %s (--key FILE)\n", argv[i]);
        return 2;
      }
      key_file = argv[i + 1];
    }
    return logger::check_log(path, key_file);
  }
  if (mode == "taylor") return logger::taylor_sizes(path);
  if (mode == "compare-replay") {
    std::string url;
    double timeout = 10;
    for (int i = 3; i + 1 < argc; i += 2) {
      if (!std::strcmp(argv[i], "--lcm-url")) url = argv[i + 1];
      else if (!std::strcmp(argv[i], "--timeout")) timeout = std::atof(argv[i + 1]);
    }
    return logger::compare_replay(path, url, timeout);
  }
  std::fprintf(stderr, "marsim-log: unknown mode %s (check, taylor, compare-replay; --help)\n", mode.c_str());
  return 2;
}
