# The compiled Taylor kernels: gen_kernels records the flight model's tapes
# and writes their recurrences as C++ (sim/taylor/gen/gen_kernels.cc).
set(MARSIM_TSI_KERNEL_FILES 8)
set(MARSIM_TSI_ISA "" CACHE STRING
    "Instruction set the generated Taylor kernels are compiled for (-march=...), e.g. x86-64-v3 for FMA and AVX2; empty: the compiler's default")
set(MARSIM_TSI_KERNEL_FLAGS "-O2" CACHE STRING "Optimisation flags of the generated Taylor kernels")
option(MARSIM_TSI_EXACT "Generated kernels in series.h's exact arithmetic (bit for bit the interpreter's without FMA)" OFF)

add_executable(gen_kernels taylor/gen/gen_kernels.cc)
target_include_directories(gen_kernels PRIVATE ${MARSIM_SOURCE_DIR})
target_link_libraries(gen_kernels PRIVATE Boost::headers)

set(kernel_dir ${CMAKE_CURRENT_BINARY_DIR}/taylor_kernels)
set(kernel_sources ${kernel_dir}/kernels.cc)
math(EXPR last_file "${MARSIM_TSI_KERNEL_FILES} - 1")
foreach(i RANGE ${last_file})
  list(APPEND kernel_sources ${kernel_dir}/kernels_${i}.cc)
endforeach()
set(gen_args ${kernel_dir} ${MARSIM_TSI_KERNEL_FILES})
if(MARSIM_TSI_EXACT)
  list(APPEND gen_args --exact)
endif()
add_custom_command(
  OUTPUT ${kernel_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${kernel_dir}
  COMMAND gen_kernels ${gen_args}
  DEPENDS gen_kernels
  COMMENT "Generating the compiled Taylor kernels"
  VERBATIM)
separate_arguments(kernel_flags UNIX_COMMAND "${MARSIM_TSI_KERNEL_FLAGS}")
if(MARSIM_TSI_ISA)
  list(APPEND kernel_flags -march=${MARSIM_TSI_ISA})
endif()
set_source_files_properties(${kernel_sources} PROPERTIES COMPILE_OPTIONS "${kernel_flags}")

add_library(marsim_sim
  flight.cc framed.cc frames.cc workshop.cc ini.cc rk_propagator.cc run.cc scenario.cc solve.cc summary.cc
  rk/tableau.cc taylor/compiled/flight_series.cc ${kernel_sources})
target_include_directories(marsim_sim PUBLIC ${MARSIM_SOURCE_DIR})
target_link_libraries(marsim_sim PUBLIC marsim_atmosphere Boost::headers ${QUADMATH_LIBRARY})

add_executable(marsim-solo marsim_solo.cc)
target_link_libraries(marsim-solo PRIVATE marsim_sim marsim_guidance Boost::program_options)

add_executable(marsim-integrator marsim_integrator.cc)
target_link_libraries(marsim-integrator PRIVATE marsim_net_sim)

add_subdirectory(test)
