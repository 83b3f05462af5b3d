# The executables: each a thin shell of argument parsing and wiring.
add_subdirectory(options)  # the tools' command line
add_executable(marsim-solo marsim_solo.cc)
target_link_libraries(marsim-solo PRIVATE marsim_guidance marsim_workshop marsim_flight marsim_propagators
                      marsim_model marsim_atmosphere marsim_trajectory marsim_text Boost::program_options)

add_executable(marsim-integrator marsim_integrator.cc progress.cc)
target_link_libraries(marsim-integrator PRIVATE marsim_flight_lcm marsim_atmosphere_lcm marsim_lockstep marsim_flight marsim_model
                      marsim_model_lcm)

add_executable(marsim-guidance marsim_guidance.cc)
target_link_libraries(marsim-guidance PRIVATE marsim_guidance marsim_flight_lcm marsim_flight marsim_scenario
                      marsim_lockstep marsim_lcmtypes)

add_executable(marsim-atmosphere marsim_atmosphere.cc atmosphere_serve.cc)
target_link_libraries(marsim-atmosphere PRIVATE marsim_scenario marsim_atmosphere_lcm marsim_atmosphere marsim_constants marsim_model
                      marsim_lockstep marsim_lcmtypes marsim_tool_options)

add_executable(marsim-logger marsim_logger.cc)
target_link_libraries(marsim-logger PRIVATE marsim_logger marsim_atmosphere_lcm marsim_trajectory marsim_scenario
                      marsim_lockstep marsim_lcmtypes)

add_executable(marsim-log marsim_log.cc)
target_link_libraries(marsim-log PRIVATE marsim_logger marsim_tool_options marsim_lockstep)

add_executable(marsim-sweep marsim_sweep.cc)
target_link_libraries(marsim-sweep PRIVATE marsim_study marsim_ensemble Boost::program_options)
# Every tool answers --version and --help (marsim/version.h).
foreach(t marsim-solo marsim-integrator marsim-guidance marsim-atmosphere marsim-logger marsim-log marsim-sweep)
  target_link_libraries(${t} PRIVATE marsim_version)
endforeach()
# The tools that fly take --isa and print the instruction set (sim/isa).
foreach(t marsim-solo marsim-integrator marsim-sweep)
  target_link_libraries(${t} PRIVATE marsim_isa)
endforeach()
# apps/exit_codes.h takes the lost participant's code from the lockstep
# protocol's table (lockstep/exit_codes.h, constants only); the tools that do
# not link the protocol see that one header's folder, not its library.
foreach(t marsim-solo marsim-sweep)
  target_include_directories(${t} PRIVATE $<TARGET_PROPERTY:marsim_lockstep,INTERFACE_INCLUDE_DIRECTORIES>)
endforeach()
