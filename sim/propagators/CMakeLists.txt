# Integrators of the flight model behind one interface: TSI (interpreted,
# or compiled kernels generated at build time), Runge-Kutta.

# The compiled Taylor kernels: their generator, the kernel libraries and
# their options (compiled/CMakeLists.txt).
add_subdirectory(compiled)

marsim_library(marsim_propagators sim/propagators
               SOURCES rk_propagator.cc rk_dense.cc make_propagator.cc compiled/flight_series.cc
               DEPENDS PUBLIC marsim_model PRIVATE marsim_constants PUBLIC marsim_taylor marsim_rk PRIVATE marsim_tsi_kernels PUBLIC Boost::headers ${QUADMATH_LIBRARY})
# PUBLIC: the headers hold the model, the Taylor engine's tapes and step rules, the Runge-Kutta tableaux
# and float128 (Boost.Multiprecision, libquadmath); the kernels and constants only in the .cc files.

if(MARSIM_BUILD_TESTS)
  marsim_gtest(compiled_kernels_test compiled/test/compiled_kernels_test.cc DEPENDS marsim_flight marsim_kernels_exact marsim_propagators marsim_taylor)
endif()
marsim_gtest(rk_knots_test test/rk_knots_test.cc DEPENDS marsim_flight marsim_propagators)
marsim_gtest(rk_dense_test test/rk_dense_test.cc DEPENDS marsim_flight marsim_propagators)
marsim_gtest(tsi_flat_drag_test test/tsi_flat_drag_test.cc DEPENDS marsim_flight marsim_propagators)
