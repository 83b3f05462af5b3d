// Reading a run's event log (run.lcmlog): checking it, the Taylor
// coefficients' sizes, and comparing a replaying guidance computer's
// commands with the logged ones. Each returns the tool's exit code and
// prints its findings.
#pragma once

#include <string>

namespace marsim::logger {

// Decodes every message, checks that the frames are all there, and
// rebuilds the trajectory between frames from the Taylor telemetry (dense
// output): each step must start where the one before ended and the last
// step of a frame must end on the next frame's logged state.
int check_log(const std::string& path);

// Per Taylor step and order k, the largest |c_k| h^k (CSV on stdout).
int taylor_sizes(const std::string& path);

// Listens for a replaying guidance computer's MARSIM_COMMAND_REPLAY and
// compares each command with the logged one of the same frame.
int compare_replay(const std::string& path, const std::string& url, double timeout_s);

}  // namespace marsim::logger
