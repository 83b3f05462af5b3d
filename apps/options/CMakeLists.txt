# The tools' command line (Boost.Program_options with their messages):
# marsim-atmosphere, marsim-log and the benchmarks' tsi_vs_rkf78 and
# marsim-lcm-rtt.
marsim_library(marsim_tool_options apps/options SOURCES tool_options.cc DEPENDS PUBLIC Boost::program_options)
# PUBLIC: tool_options.h takes its descriptions. Its exit 2 is apps/exit_codes.h's kBadInput, which
# this library below the apps does not include (it would need lockstep's table).
marsim_gtest(tool_options_test test/tool_options_test.cc DEPENDS marsim_tool_options)
