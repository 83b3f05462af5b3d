# The lockstep protocol over LCM (docs/lockstep.md): the node, the clock,
# the participants' loop, their answer cache, the abort, the shared command
# line, message authentication. Knows messages and frames, no physics.
marsim_library(marsim_lockstep lockstep SOURCES node.cc udpm_node.cc memory_bus.cc counts.cc participant.cc process_options.cc clock.cc abort.cc auth.cc
               DEPENDS marsim_lcmtypes Boost::program_options Sodium::sodium)
marsim_gtest(answer_cache_test test/answer_cache_test.cc DEPENDS marsim_lockstep)
marsim_gtest(auth_test test/auth_test.cc DEPENDS marsim_lockstep)
marsim_gtest(counts_test test/counts_test.cc DEPENDS marsim_lockstep)
marsim_gtest(memory_bus_test test/memory_bus_test.cc DEPENDS marsim_lockstep)
marsim_gtest(clock_test test/clock_test.cc DEPENDS marsim_lockstep)
marsim_gtest(participant_test test/participant_test.cc DEPENDS marsim_lockstep)
