# The record of a run: assembling frames into the event log, and reading
# logs back (check, Taylor coefficients, replay comparison).
add_subdirectory(trajectory)
marsim_library(marsim_logger logger SOURCES frame_log.cc log_tools.cc log_check.cc log_scan.cc run_recorder.cc
               DEPENDS PUBLIC marsim_lockstep marsim_lcmtypes marsim_trajectory marsim_model marsim_atmosphere
                       PRIVATE marsim_model_lcm marsim_text)
# PUBLIC: frame_log.h, log_scan.h and run_recorder.h take lockstep's Node and key, messages, the
# trajectory writer, the planet and the atmosphere profile; the telemetry's decoding only in run_recorder.cc.
marsim_gtest(frame_log_test test/frame_log_test.cc DEPENDS marsim_logger)
marsim_gtest(log_scan_test test/log_scan_test.cc DEPENDS marsim_logger)
