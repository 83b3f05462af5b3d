# The lockstep protocol over LCM (docs/lockstep.md): the node, the clock,
# the participants' loop, their answer cache, the abort, the shared command
# line. Knows messages and frames, no physics.
marsim_library(marsim_lockstep lockstep SOURCES node.cc participant.cc process_options.cc
               DEPENDS marsim_lcmtypes Boost::program_options)
