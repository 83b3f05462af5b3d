function(marsim_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE marsim_sim GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}"
                             MARSIM_SOLO="$<TARGET_FILE:marsim-solo>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

marsim_test(recurrences_test)
marsim_test(workshop_test)
marsim_test(flight_test)
marsim_test(scenario_test)
marsim_test(compiled_kernels_test)
