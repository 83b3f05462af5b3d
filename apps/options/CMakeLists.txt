# The tools' command line (Boost.Program_options with their messages):
# marsim-atmosphere, marsim-log and the benchmarks' tsi_vs_rkf78 and
# marsim-lcm-rtt.
marsim_library(marsim_tool_options apps/options SOURCES tool_options.cc DEPENDS Boost::program_options)
marsim_gtest(tool_options_test test/tool_options_test.cc DEPENDS marsim_tool_options)
