# The flight's telemetry (steps and events, sim/model/telemetry.h) as LCM
# messages and back: for the integrator and the logger, neither flying.
marsim_library(marsim_model_lcm sim/model/lcm SOURCES telemetry_codec.cc
               DEPENDS PUBLIC marsim_model marsim_lcmtypes)  # telemetry_codec.h: records <-> messages
