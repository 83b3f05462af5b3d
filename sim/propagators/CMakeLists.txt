# Integrators of the flight model behind one interface: TSI, Runge-Kutta.
marsim_library(marsim_propagators sim/propagators SOURCES rk_propagator.cc make_propagator.cc
               DEPENDS marsim_model marsim_taylor marsim_rk Boost::headers ${QUADMATH_LIBRARY})
