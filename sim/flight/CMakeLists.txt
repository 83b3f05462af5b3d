# A scenario made ready and flown: setup, the flight sequencer (burn,
# staging, coast, circularisation in frames), runs by method, summary,
# targeting.
marsim_library(marsim_flight sim/flight SOURCES setup.cc ending.cc sequencer.cc run.cc summary.cc solve.cc console.cc table_coverage.cc
               DEPENDS PUBLIC marsim_scenario marsim_propagators marsim_model PRIVATE marsim_taylor marsim_text marsim_isa PUBLIC marsim_atmosphere ${QUADMATH_LIBRARY})
# PUBLIC: setup.h, sequencer.h and ending.h hold the Scenario, propagators, the telemetry records, the
# atmosphere grid and profile, and FlightResult<quad> (libquadmath); the Taylor engine only in the .cc files.
target_link_libraries(marsim_flight PRIVATE nlohmann_json::nlohmann_json)  # summary.cc only
marsim_gtest(flight_test test/flight_test.cc DEPENDS marsim_flight marsim_model marsim_propagators)
marsim_gtest(sequencer_test test/sequencer_test.cc DEPENDS marsim_flight)
marsim_gtest(ending_test test/ending_test.cc DEPENDS marsim_flight)
marsim_gtest(atmosphere_cache_test test/atmosphere_cache_test.cc DEPENDS marsim_flight marsim_scenario)
marsim_gtest(table_coverage_test test/table_coverage_test.cc DEPENDS marsim_flight)
