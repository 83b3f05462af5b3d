# The record of a run: assembling frames into the event log, and reading
# logs back (check, Taylor coefficients, replay comparison).
marsim_library(marsim_logger logger SOURCES frame_log.cc log_tools.cc log_check.cc log_scan.cc
               DEPENDS PUBLIC marsim_lockstep marsim_lcmtypes)  # frame_log.h, log_scan.h: lockstep's Node and key, messages
marsim_gtest(frame_log_test test/frame_log_test.cc DEPENDS marsim_logger)
marsim_gtest(log_scan_test test/log_scan_test.cc DEPENDS marsim_logger)
