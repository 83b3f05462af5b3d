# The lockstep protocol over LCM (docs/lockstep.md): the node, the clock,
# the participants' loop, their answer cache, the abort, the shared command
# line, message authentication. Knows messages and frames, no physics.
marsim_library(marsim_lockstep lockstep SOURCES node.cc udpm_node.cc memory_bus.cc counts.cc participant.cc process_options.cc clock.cc abort.cc auth.cc
               DEPENDS PUBLIC marsim_lcmtypes Boost::program_options PRIVATE Sodium::sodium)
# PUBLIC: the headers take messages (participant.h, clock.h, counts.h: marsim/*_t.hpp), lcm::LCM
# (node.h) and Boost.Program_options (process_options.h); libsodium only in auth.cc.
marsim_gtest(answer_cache_test test/answer_cache_test.cc DEPENDS marsim_lockstep)
marsim_gtest(auth_test test/auth_test.cc DEPENDS marsim_lockstep)
marsim_gtest(counts_test test/counts_test.cc DEPENDS marsim_lockstep)
marsim_gtest(memory_bus_test test/memory_bus_test.cc DEPENDS marsim_lockstep marsim_lcmtypes)
marsim_gtest(clock_test test/clock_test.cc DEPENDS marsim_lockstep)
marsim_gtest(participant_test test/participant_test.cc DEPENDS marsim_lockstep)
