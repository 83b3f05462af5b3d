// The exit status of every marsim tool (docs/exit-codes.md): a script or a
// sweep can tell a finished, correct run from each way a run fails.
#pragma once

#include "lockstep/exit_codes.h"

namespace marsim::exit_code {

inline constexpr int kOk = 0;             // complete and correct, as planned
inline constexpr int kFailure = 1;        // an internal error (a bug: please report it)
inline constexpr int kBadInput = 2;       // a bad scenario, table, sweep file or argument
inline constexpr int kOffPlan = 3;        // the flight ended otherwise than planned (impact, cap, non-finite)
// A process of a distributed run stopped answering or died: the lockstep
// protocol's code (lockstep/exit_codes.h; the clock's and the participants' are one).
inline constexpr int kLostParticipant = lockstep::exit_code::kExitAbort;
static_assert(lockstep::exit_code::kExitLost == kLostParticipant, "one code for a lost participant");
inline constexpr int kIo = 5;             // an output could not be written completely
inline constexpr int kInterrupted = 130;  // stopped by SIGINT or SIGTERM

}  // namespace marsim::exit_code
