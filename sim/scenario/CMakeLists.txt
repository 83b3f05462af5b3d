# Scenario files: the INI reader and the typed, validated scenario.
marsim_library(marsim_scenario sim/scenario SOURCES ini.cc section_reader.cc scenario.cc data_path.cc DEPENDS marsim_model marsim_propagators)
# Data paths: beside the scenario, then the installed and the source data folders.
set_source_files_properties(data_path.cc PROPERTIES COMPILE_DEFINITIONS
  "MARSIM_INSTALLED_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/marsim/data\";MARSIM_SOURCE_DATA_DIR=\"${MARSIM_SOURCE_DIR}/data\"")
marsim_gtest(data_path_test test/data_path_test.cc DEPENDS marsim_scenario)
marsim_gtest(scenario_test test/scenario_test.cc DEPENDS marsim_scenario
             DEFINES MARSIM_SOLO="$<TARGET_FILE:marsim-solo>")
