# The flight's data as LCM messages and back (commands, states, the run summary;
# the telemetry's codec is sim/model/lcm).
marsim_library(marsim_flight_lcm sim/lcm SOURCES command_codec.cc flight_messages.cc
               DEPENDS PUBLIC marsim_flight PRIVATE marsim_model PUBLIC marsim_lcmtypes)
# PUBLIC: the codecs' headers take the flight's records and give messages.
marsim_gtest(flight_codec_test test/flight_codec_test.cc DEPENDS marsim_flight_lcm marsim_model_lcm)
