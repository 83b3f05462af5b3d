#include "lockstep/process_options.h"

#include <cstdio>
#include <iostream>

namespace po = boost::program_options;

namespace marsim::lockstep {

int parse_process_options(int argc, char** argv, const std::string& program,
                          po::options_description extra, bool needs_scenario, ProcessOptions& o) {
  po::options_description opts(program + (needs_scenario ? " SCENARIO" : "") + " [options]");
  opts.add_options()("help,h", "this help")(
      "run-id", po::value(&o.run_id), "run identifier (all processes of a run share it)")(
      "lcm-url", po::value(&o.url), "LCM URL (default: LCM_DEFAULT_URL)")(
      "key", po::value(&o.key_file),
      "authenticate every message with the 32-byte key in this file (mode 0600; raw or 64 hex digits)")(
      "timeout", po::value(&o.timeout_s), "silence [s] after which the run is given up")(
      "join-timeout", po::value(&o.join_timeout_s),
      "at start-up, wait this long [s] (at least --timeout) for the other processes, e.g. on other hosts")(
      "drop-rate", po::value(&o.drop_rate), "test only: drop this fraction of received messages")(
      "seed", po::value(&o.seed), "seed of the drop-rate generator");
  if (needs_scenario)
    opts.add_options()("scenario", po::value(&o.scenario), "scenario file")(
        "set", po::value(&o.sets)->composing(), "override a key: section.key=value");
  opts.add(extra);
  po::positional_options_description pos;
  if (needs_scenario) pos.add("scenario", 1);
  try {
    po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), o.vm);
    po::notify(o.vm);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return 2;
  }
  if (o.vm.count("help") || (needs_scenario && o.scenario.empty())) {
    std::cout << opts << "\n";
    return o.vm.count("help") ? 0 : 2;
  }
  if (!(o.timeout_s > 0)) {
    std::fprintf(stderr, "%s: --timeout must be > 0\n", program.c_str());
    return 2;
  }
  if (!(o.join_timeout_s > 0)) {
    std::fprintf(stderr, "%s: --join-timeout must be > 0\n", program.c_str());
    return 2;
  }
  if (o.vm.count("key")) {
    try {
      o.key = load_key(o.key_file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: --key: %s\n", program.c_str(), e.what());
      return 2;
    }
  }
  return -1;
}

}  // namespace marsim::lockstep
