add_executable(atmosphere_test atmosphere_test.cc)
target_link_libraries(atmosphere_test PRIVATE marsim_atmosphere GTest::gtest_main)
target_compile_definitions(atmosphere_test PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}")
gtest_discover_tests(atmosphere_test DISCOVERY_TIMEOUT 60)
