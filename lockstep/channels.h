// Channel names of a run (docs/lockstep.md, "Channels and types"). The
// protocol's own (tick, ack, abort) and the flight's, named here so every
// process and tool spells them alike; lockstep itself knows nothing of the
// flight's messages on them.
#pragma once

namespace marsim::lockstep {

inline const char* const kTick = "MARSIM_TICK";
inline const char* const kAck = "MARSIM_ACK";
inline const char* const kAbort = "MARSIM_ABORT";
inline const char* const kCommand = "MARSIM_COMMAND";
inline const char* const kAtmosphere = "MARSIM_ATMOSPHERE";
inline const char* const kTaylor = "MARSIM_TAYLOR";
inline const char* const kEvent = "MARSIM_EVENT";
inline const char* const kSummary = "MARSIM_SUMMARY";
inline const char* const kAtmQuery = "MARSIM_ATM_QUERY";
inline const char* const kAtmReply = "MARSIM_ATM_REPLY";

}  // namespace marsim::lockstep
