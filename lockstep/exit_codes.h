// The exit codes of the lockstep protocol (docs/exit-codes.md), at the
// lowest layer that uses them; apps/exit_codes.h builds its table on these.
#pragma once

namespace marsim::lockstep::exit_code {

// The clock published an abort: a participant was silent for its timeout,
// did not answer the start-up handshake, or aborted the run itself.
inline constexpr int kExitAbort = 4;
// A participant gave the run up: an abort from anyone, or a silent clock.
inline constexpr int kExitLost = 4;

}  // namespace marsim::lockstep::exit_code
