# The workshop's integration exercises (decay, harmonic oscillator).
marsim_library(marsim_workshop sim/workshop SOURCES workshop.cc workshop_report.cc DEPENDS marsim_scenario marsim_text marsim_taylor marsim_rk)
target_link_libraries(marsim_workshop PRIVATE nlohmann_json::nlohmann_json)  # workshop_report.cc only
marsim_gtest(workshop_test test/workshop_test.cc DEPENDS marsim_workshop)
marsim_gtest(scenario_docs_test test/scenario_docs_test.cc DEPENDS marsim_workshop)
