# The flight's data as LCM messages and back (commands, states, telemetry).
marsim_library(marsim_flight_lcm sim/lcm SOURCES command_codec.cc flight_messages.cc
               DEPENDS marsim_flight marsim_model marsim_lcmtypes)
marsim_gtest(flight_codec_test test/flight_codec_test.cc DEPENDS marsim_flight_lcm)
