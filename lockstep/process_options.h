// The command line every marsim process shares: the scenario and its
// overrides, the run id, the LCM URL, the message key, the silence timeout
// and the test-only fault injection.
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lockstep/node.h"
#include "lockstep/participant.h"

namespace marsim::lockstep {

struct ProcessOptions {
  std::string scenario;
  std::vector<std::string> sets;
  std::int64_t run_id = 1;
  std::string url;
  double timeout_s = 5.0;
  double join_timeout_s = 10.0;  // --join-timeout: the start-up's wait for the others [s]
  double drop_rate = 0.0;
  std::uint64_t seed = 1;
  std::string key_file;     // --key: empty, none
  std::optional<Key> key;   // read from key_file
  boost::program_options::variables_map vm;

  NodeOptions node(const std::string& name) const { return {name, run_id, url, drop_rate, seed, key}; }
  ParticipantOptions participant() const {
    ParticipantOptions p;
    p.timeout_s = timeout_s;
    p.join_timeout_s = join_timeout_s;
    return p;
  }
};

// Adds the shared options to `extra` and parses. Returns -1 to go on, else
// the exit code (0 after --help, 2 for a bad command line or key file; the
// message is printed as "<program>: ...").
int parse_process_options(int argc, char** argv, const std::string& program,
                          boost::program_options::options_description extra, bool needs_scenario,
                          ProcessOptions& out);

}  // namespace marsim::lockstep
