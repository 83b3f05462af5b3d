# Runge-Kutta tableaux and the generic explicit stepper. Generic: knows no model.
marsim_library(marsim_rk sim/rk SOURCES tableau.cc)
marsim_gtest(stepper_test test/stepper_test.cc DEPENDS marsim_rk)
