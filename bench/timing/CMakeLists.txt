# The timing protocol of the benchmarks (warm, interleaved rounds, minima,
# repeats and their spread): it knows no model and depends on nothing, so
# the study can link it too.
marsim_library(marsim_timing bench/timing SOURCES timing_protocol.cc)
marsim_gtest(timing_protocol_test test/timing_protocol_test.cc DEPENDS marsim_timing)
