// Ending a run from any process: the abort message, repeated because udpm
// may drop any one copy, and the line the user reads.
#pragma once

#include <string>

#include "lockstep/node.h"

namespace marsim::lockstep {

inline constexpr int kAbortRepeats = 5;

// Publishes abort_t {run id, this node's name, reason} kAbortRepeats times
// and prints "marsim-<name>: <what>: <reason>" on stderr.
void publish_abort(Node& node, const std::string& reason, const std::string& what = "run aborted");

}  // namespace marsim::lockstep
