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

# The generator's transcription checked bit for bit: the same kernels in
# series.h's exact arithmetic, for compiled_kernels_test only. Built without
# optimisation (quick; IEEE double arithmetic is the same at any level).
set(exact_dir ${CMAKE_CURRENT_BINARY_DIR}/taylor_kernels_exact)
set(exact_sources ${exact_dir}/kernels.cc ${exact_dir}/kernels_0.cc ${exact_dir}/kernels_1.cc)
add_custom_command(
  OUTPUT ${exact_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${exact_dir}
  COMMAND gen_kernels ${exact_dir} 2 --exact
  DEPENDS gen_kernels
  COMMENT "Generating the exact Taylor kernels (tests)"
  VERBATIM)
set_source_files_properties(${exact_sources} PROPERTIES COMPILE_OPTIONS "-O0")
add_library(marsim_kernels_exact STATIC ${exact_sources})
target_include_directories(marsim_kernels_exact PRIVATE ${MARSIM_SOURCE_DIR})
target_link_libraries(marsim_kernels_exact PRIVATE Boost::headers)
target_link_libraries(compiled_kernels_test PRIVATE marsim_kernels_exact)
