add_library(marsim_sim
  flight.cc framed.cc frames.cc workshop.cc ini.cc rk_propagator.cc run.cc scenario.cc solve.cc summary.cc
  rk/tableau.cc)
target_include_directories(marsim_sim PUBLIC ${MARSIM_SOURCE_DIR})
target_link_libraries(marsim_sim PUBLIC marsim_atmosphere Boost::headers ${QUADMATH_LIBRARY})

add_executable(marsim-solo marsim_solo.cc)
target_link_libraries(marsim-solo PRIVATE marsim_sim marsim_guidance Boost::program_options)

add_executable(marsim-integrator marsim_integrator.cc)
target_link_libraries(marsim-integrator PRIVATE marsim_net_sim)

add_subdirectory(test)
