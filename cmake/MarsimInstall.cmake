# cmake --install build --prefix P (docs/install.md): the tools and
# scripts, the libraries with their headers, the message types (C++,
# Python, Java), scenarios, sweeps and data, the worked example, and a
# package config for find_package(marsim) with the umbrella target
# marsim::sim. The libraries install themselves (marsim_library).
include(CMakePackageConfigHelpers)

# The physics as one target: the flight with its guidance and the workshop
# problems (and through them scenario, propagators, model, atmosphere, ...).
add_library(marsim_sim INTERFACE)
target_link_libraries(marsim_sim INTERFACE marsim_flight marsim_guidance marsim_workshop)
set_target_properties(marsim_sim PROPERTIES EXPORT_NAME sim)
add_library(marsim::sim ALIAS marsim_sim)
# A sanitized build's libraries need the sanitizers in whatever links them.
if(MARSIM_SANITIZE)
  target_compile_options(marsim_sim INTERFACE ${marsim_sanitize_flags})
  target_link_options(marsim_sim INTERFACE ${marsim_sanitize_flags})
endif()
install(TARGETS marsim_sim EXPORT marsimTargets)

set(marsim_tools marsim-solo marsim-integrator marsim-guidance marsim-atmosphere marsim-logger marsim-log
    marsim-sweep)
foreach(t tsi_vs_rkf78 marsim-lcm-rtt atmosphere_bench)
  if(TARGET ${t})
    list(APPEND marsim_tools ${t})
  endif()
endforeach()
install(TARGETS ${marsim_tools} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(MARSIM_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/marsim)
# (not the variants tests leave in scenarios/ while they run, nor a build of the example)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scenarios/ DESTINATION ${MARSIM_INSTALL_DATA_DIR}/scenarios
        PATTERN ".test_variant_*" EXCLUDE)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/ DESTINATION ${MARSIM_INSTALL_DATA_DIR}/data)
# The sweeps keep their place beside the scenarios (scenario = ../../scenarios/...).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/study/sweeps/ DESTINATION ${MARSIM_INSTALL_DATA_DIR}/study/sweeps)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/examples/ DESTINATION ${MARSIM_INSTALL_DATA_DIR}/examples PATTERN "build*" EXCLUDE)
# share/marsim/VERSION marks an install: scripts/run.sh, spy.sh and
# marsim-view, installed, find the tools and their files relative to
# themselves through it, and read the version from it (no CMakeLists.txt).
file(WRITE ${CMAKE_BINARY_DIR}/VERSION "${PROJECT_VERSION}\n")
install(FILES ${CMAKE_BINARY_DIR}/VERSION DESTINATION ${MARSIM_INSTALL_DATA_DIR})
include(${CMAKE_SOURCE_DIR}/cmake/MarsimInstallScripts.cmake)

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/marsim)
install(EXPORT marsimTargets NAMESPACE marsim:: DESTINATION ${config_dir})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/marsimConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/marsimConfig.cmake INSTALL_DESTINATION ${config_dir}
                              PATH_VARS MARSIM_INSTALL_DATA_DIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/marsimConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/marsimConfig.cmake ${CMAKE_BINARY_DIR}/marsimConfigVersion.cmake
              ${CMAKE_SOURCE_DIR}/cmake/FindLCM.cmake ${CMAKE_SOURCE_DIR}/cmake/FindSodium.cmake
              DESTINATION ${config_dir})

# One install for the tests that read it (install.consumer, tools.help_version):
# the fixture install.prefix puts the build into build/test-prefix first.
# install.consumer: every tool, marsim-run, the Python package and the
# example, from the prefix alone (docs/install.md, The tests of the install).
if(MARSIM_BUILD_TESTS)
  add_test(NAME install.prefix COMMAND bash ${CMAKE_SOURCE_DIR}/tests/install_prefix.sh)
  set_tests_properties(install.prefix PROPERTIES
                       ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR};MARSIM_TEST_PREFIX=${MARSIM_TEST_PREFIX}"
                       FIXTURES_SETUP marsim_install TIMEOUT 120 LABELS system)
  # The consumer test: a project outside the tree builds against the install.
  add_test(NAME install.consumer COMMAND bash ${CMAKE_SOURCE_DIR}/tests/install_consumer.sh)
  set_tests_properties(install.consumer PROPERTIES
                       ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR};MARSIM_TEST_PREFIX=${MARSIM_TEST_PREFIX}"
                       TIMEOUT 300 FIXTURES_REQUIRED marsim_install LABELS system)
endif()
