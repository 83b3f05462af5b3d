add_executable(guidance_test guidance_test.cc)
target_link_libraries(guidance_test PRIVATE marsim_guidance GTest::gtest_main)
target_compile_definitions(guidance_test PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}")
gtest_discover_tests(guidance_test DISCOVERY_TIMEOUT 60)
