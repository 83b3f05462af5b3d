# The benchmarks' timing protocol (a library the study can share).
add_subdirectory(timing)

add_executable(tsi_vs_rkf78 tsi_vs_rkf78.cc)
target_link_libraries(tsi_vs_rkf78 PRIVATE marsim_flight marsim_version)
target_compile_definitions(tsi_vs_rkf78 PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}")

add_executable(marsim-lcm-rtt lcm_rtt.cc)
target_link_libraries(marsim-lcm-rtt PRIVATE marsim_lockstep marsim_version)

if(benchmark_FOUND)
  add_executable(atmosphere_bench atmosphere_bench.cc)
  target_link_libraries(atmosphere_bench PRIVATE marsim_atmosphere benchmark::benchmark marsim_version)
  target_compile_definitions(atmosphere_bench PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}")
endif()

if(benchmark_FOUND)
  # marsim-sweep's throughput against a plain loop (docs/sweeps.md).
  add_executable(sweep_bench sweep_bench.cc)
  target_link_libraries(sweep_bench PRIVATE marsim_study benchmark::benchmark)
  target_compile_definitions(sweep_bench PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}")
endif()
