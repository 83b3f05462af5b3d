# The flight model: constants, drag, the equations of motion (one template
# over the scalar), launch conversion and derived outputs.
marsim_library(marsim_model sim/model SOURCES reference_frames.cc DEPENDS PUBLIC marsim_atmosphere marsim_constants)
# PUBLIC: flight_model.h and reference_frames.h hold an atmosphere::Profile and the constants.
add_subdirectory(lcm)
marsim_gtest(reference_frames_test test/reference_frames_test.cc DEPENDS marsim_model marsim_constants)
