marsim_gtest(dispersion_test dispersion_test.cc DEPENDS marsim_atmosphere)
marsim_gtest(dispersion_fit_test dispersion_fit_test.cc DEPENDS marsim_atmosphere Eigen3::Eigen)
marsim_gtest(atmosphere_test atmosphere_test.cc DEPENDS marsim_atmosphere marsim_constants)

# The fuzz corpus of the table reader and the fit, and of marsim-atmosphere
# fit as a process (bounded: a few seconds; the timeout catches a hang).
add_executable(table_fuzz_test table_fuzz_test.cc)
target_link_libraries(table_fuzz_test PRIVATE marsim_atmosphere marsim_testing GTest::gtest_main)
target_compile_definitions(table_fuzz_test PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}"
                           MARSIM_ATMOSPHERE_TOOL="$<TARGET_FILE:marsim-atmosphere>")
add_dependencies(table_fuzz_test marsim-atmosphere)
gtest_discover_tests(table_fuzz_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

add_executable(atmosphere_cli_test cli_test.cc)
target_link_libraries(atmosphere_cli_test PRIVATE marsim_testing GTest::gtest_main)
# marsim-solo too: the table cases end to end (a flight on a bad table).
target_compile_definitions(atmosphere_cli_test PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}"
                           MARSIM_ATMOSPHERE_TOOL="$<TARGET_FILE:marsim-atmosphere>"
                           MARSIM_SOLO="$<TARGET_FILE:marsim-solo>")
add_dependencies(atmosphere_cli_test marsim-atmosphere marsim-solo)
gtest_discover_tests(atmosphere_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
