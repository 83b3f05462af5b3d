// The exit status of every marsim tool (docs/exit-codes.md): a script or a
// sweep can tell a finished, correct run from each way a run fails.
#pragma once

namespace marsim::exit_code {

inline constexpr int kOk = 0;             // complete and correct, as planned
inline constexpr int kFailure = 1;        // an internal error (a bug: please report it)
inline constexpr int kBadInput = 2;       // a bad scenario, table, sweep file or argument
inline constexpr int kOffPlan = 3;        // the flight ended otherwise than planned (impact, cap, non-finite)
inline constexpr int kLostParticipant = 4;  // a process of a distributed run stopped answering or died
inline constexpr int kIo = 5;             // an output could not be written completely
inline constexpr int kInterrupted = 130;  // stopped by SIGINT or SIGTERM

}  // namespace marsim::exit_code
