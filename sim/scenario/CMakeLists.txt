# Scenario files: the INI reader and the typed, validated scenario.
marsim_library(marsim_scenario sim/scenario SOURCES ini.cc section_reader.cc scenario.cc DEPENDS marsim_model marsim_propagators)
marsim_gtest(scenario_test test/scenario_test.cc DEPENDS marsim_scenario
             DEFINES MARSIM_SOLO="$<TARGET_FILE:marsim-solo>")
marsim_gtest(scenario_hardening_test test/hardening_test.cc DEPENDS marsim_scenario
             DEFINES MARSIM_SOLO="$<TARGET_FILE:marsim-solo>")
