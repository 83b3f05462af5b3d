// marsim-echo: a test participant built from the lockstep library alone.
// It joins a distributed run as one more process the clock waits on
// (marsim-integrator --participant NAME) and acknowledges every tick,
// knowing nothing of the flight (tests/fifth_participant.sh).
//
//   marsim-echo [--name echo] [--run-id N] [--lcm-url URL] [--key FILE] [--timeout S]
//               [--silent-from FRAME]
//
// --version, --help as every tool. --silent-from: stop acknowledging at that frame (the clock must then
// abort the run naming it). Exit codes as every participant's
// (docs/exit-codes.md).
#include <boost/program_options.hpp>
#include <cstdio>
#include <limits>
#include <string>

#include "lockstep/participant.h"
#include "lockstep/process_options.h"
#include "lockstep/udpm_node.h"
#include "marsim/version.h"

namespace po = boost::program_options;
using namespace marsim;

int main(int argc, char** argv) {
  if (answer_version(argc, argv, "marsim-echo")) return 0;
  lockstep::ProcessOptions o;
  std::string name = "echo";
  std::int64_t silent_from = std::numeric_limits<std::int64_t>::max();
  po::options_description extra("echo");
  extra.add_options()("version", "print the version")("name", po::value(&name), "the participant's name (as given to --participant)")(
      "silent-from", po::value(&silent_from), "stop acknowledging at this frame (test of a silent participant)");
  if (int rc = lockstep::parse_process_options(argc, argv, "marsim-echo", extra, false, o); rc >= 0) return rc;
  try {
    lockstep::UdpmNode node(o.node(name));
    return lockstep::run_participant(node, o.participant(), [&](const frame_tick_t& t, bool) {
      if (!t.is_final && t.frame < silent_from) lockstep::send_ack(node, t.frame);
    });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "marsim-echo: %s\n", e.what());
    return 1;
  }
}
