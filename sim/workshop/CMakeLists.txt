# The workshop's integration exercises (decay, harmonic oscillator).
marsim_library(marsim_workshop sim/workshop SOURCES workshop.cc workshop_report.cc DEPENDS PUBLIC marsim_scenario PRIVATE marsim_taylor marsim_rk marsim_text)  # PUBLIC: workshop.h reads an Ini
target_link_libraries(marsim_workshop PRIVATE nlohmann_json::nlohmann_json)  # workshop_report.cc only
marsim_gtest(workshop_test test/workshop_test.cc DEPENDS marsim_workshop marsim_rk marsim_taylor)
marsim_gtest(scenario_docs_test test/scenario_docs_test.cc DEPENDS marsim_workshop marsim_scenario)
