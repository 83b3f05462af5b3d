// Reading a run's event log (run.lcmlog): checking it, the Taylor
// coefficients' sizes, and comparing a replaying guidance computer's
// commands with the logged ones. Each returns the tool's exit code and
// prints its findings.
#pragma once

#include <string>

namespace marsim::logger {

// Is the file one whole run? Its structure (whole events, numbered from 0:
// not cut, not two logs in one), every message decoding, one run id, no two
// different messages for one frame, every frame there and whole, the final
// frame and the summary; and the trajectory rebuilt between frames from the
// Taylor telemetry (dense output): each step must start where the one
// before ended and the last step of a frame must end on the next frame's
// logged state. Resent copies (in an lcm-logger capture) and other channels
// are counted, not judged. With a key file (key_file not empty), every
// event must carry its message's MAC under that key, as the run's
// processes demand (docs/lockstep.md): the first that does not is named
// (forged, or of another key) and set aside, unjudged. Prints each problem;
// 0: whole, 1: not, 2: unreadable (the log, or the key file).
int check_log(const std::string& path, const std::string& key_file = "");  // logger/log_check.cc

// Per Taylor step and order k, the largest |c_k| h^k (CSV on stdout).
int taylor_sizes(const std::string& path);

// Listens for a replaying guidance computer's MARSIM_COMMAND_REPLAY and
// compares each command with the logged one of the same frame.
int compare_replay(const std::string& path, const std::string& url, double timeout_s);

}  // namespace marsim::logger
