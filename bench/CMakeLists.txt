# The benchmarks' timing protocol, bench/timing, is added by the top
# CMakeLists.txt before study/, which links it too.

# TSI against the Runge-Kutta methods (docs/tsi.md). Its header prints the
# flags the tree was built with and the instruction set both sides run in
# (--isa: the propagators and kernels of that ISA's copy, cmake/MarsimIsa.cmake).
add_executable(tsi_vs_rkf78 tsi_vs_rkf78.cc tsi_vs_rkf78_parts.cc tsi_step_peak.cc)
target_link_libraries(tsi_vs_rkf78 PRIVATE marsim_flight marsim_ensemble marsim_study marsim_timing marsim_propagators marsim_taylor marsim_scenario marsim_version marsim_tool_options marsim_isa)
string(TOUPPER "${CMAKE_BUILD_TYPE}" marsim_bench_build_type)
target_compile_definitions(tsi_vs_rkf78 PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}"
  MARSIM_BENCH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${marsim_bench_build_type}}"
  MARSIM_BENCH_KERNEL_FLAGS="${MARSIM_TSI_KERNEL_FLAGS}")

add_executable(marsim-lcm-rtt lcm_rtt.cc)
target_link_libraries(marsim-lcm-rtt PRIVATE marsim_lockstep marsim_lcmtypes marsim_version marsim_tool_options)

if(benchmark_FOUND)
  add_executable(atmosphere_bench atmosphere_bench.cc)
  target_link_libraries(atmosphere_bench PRIVATE marsim_atmosphere marsim_constants benchmark::benchmark marsim_version)
  target_compile_definitions(atmosphere_bench PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}")
endif()

if(benchmark_FOUND)
  # marsim-sweep's throughput against a plain loop (docs/sweeps.md).
  add_executable(sweep_bench sweep_bench.cc)
  target_link_libraries(sweep_bench PRIVATE marsim_study marsim_guidance marsim_flight marsim_scenario benchmark::benchmark marsim_version)
  target_compile_definitions(sweep_bench PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}")
endif()

# Each integrator's dense output against the float128 reference (docs/trajectory.md).
add_executable(dense_accuracy dense_accuracy.cc)
target_link_libraries(dense_accuracy PRIVATE marsim_guidance marsim_flight marsim_propagators marsim_version)
target_compile_definitions(dense_accuracy PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}")
