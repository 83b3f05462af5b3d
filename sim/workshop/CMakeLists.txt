# The workshop's integration exercises (decay, harmonic oscillator).
marsim_library(marsim_workshop sim/workshop SOURCES workshop.cc workshop_report.cc DEPENDS marsim_scenario marsim_taylor marsim_rk)
marsim_gtest(workshop_test test/workshop_test.cc DEPENDS marsim_workshop)
