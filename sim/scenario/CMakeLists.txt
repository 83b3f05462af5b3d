# Scenario files: the INI reader and the typed, validated scenario.
marsim_library(marsim_scenario sim/scenario SOURCES ini.cc section_reader.cc scenario.cc data_path.cc atmosphere_setup.cc atmosphere_cache.cc DEPENDS PUBLIC marsim_model PRIVATE marsim_constants PUBLIC marsim_atmosphere marsim_taylor PRIVATE marsim_isa
               HEADERS_OF PUBLIC marsim_propagators)
# PUBLIC: scenario.h holds the model's types and an IntegratorSpec (a struct of sim/propagators/make_propagator.h,
# with the Taylor engine's step rule), atmosphere_setup.h the atmosphere's grid and profile. Of the propagators
# only headers: what reads a scenario (the atmosphere server, the logger) links no integrator.
# Data paths: beside the scenario, then the installed and the source data folders.
set_source_files_properties(data_path.cc PROPERTIES COMPILE_DEFINITIONS
  "MARSIM_INSTALLED_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/marsim/data\";MARSIM_SOURCE_DATA_DIR=\"${MARSIM_SOURCE_DIR}/data\"")
marsim_gtest(data_path_test test/data_path_test.cc DEPENDS marsim_scenario)
marsim_gtest(scenario_test test/scenario_test.cc DEPENDS marsim_scenario
             DEFINES MARSIM_SOLO="$<TARGET_FILE:marsim-solo>")
marsim_gtest(scenario_hardening_test test/hardening_test.cc DEPENDS marsim_scenario
             DEFINES MARSIM_SOLO="$<TARGET_FILE:marsim-solo>")

if(MARSIM_BUILD_TESTS)
  # The scenario fuzz corpus, run through marsim-solo as a process (bounded:
  # a few seconds a scenario; timeout(1) catches a hang).
  add_executable(scenario_fuzz_test test/scenario_fuzz_test.cc)
  target_link_libraries(scenario_fuzz_test PRIVATE marsim_testing GTest::gtest_main)
  target_compile_definitions(scenario_fuzz_test PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}"
                             MARSIM_SOLO="$<TARGET_FILE:marsim-solo>")
  add_dependencies(scenario_fuzz_test marsim-solo)
  # Under the sanitizers a scenario's 110 cases take about 95 s (2 s without): room for a slower machine.
  gtest_discover_tests(scenario_fuzz_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
