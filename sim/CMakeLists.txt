# The simulation: from the model (pure functions of the state) up to the
# flight sequencer and the summary. No LCM below sim/lcm.
add_subdirectory(isa)  # the instruction sets built and this CPU's
add_subdirectory(taylor)
add_subdirectory(rk)
add_subdirectory(model)
add_subdirectory(propagators)
add_subdirectory(ensemble)  # flights in SIMD lanes (marsim-sweep --lanes)
add_subdirectory(scenario)
add_subdirectory(flight)
add_subdirectory(workshop)
add_subdirectory(lcm)
