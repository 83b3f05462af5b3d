add_executable(tsi_vs_rkf78 tsi_vs_rkf78.cc)
target_link_libraries(tsi_vs_rkf78 PRIVATE marsim_sim)
target_compile_definitions(tsi_vs_rkf78 PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}")

add_executable(marsim-lcm-rtt lcm_rtt.cc)
target_link_libraries(marsim-lcm-rtt PRIVATE marsim_net)
