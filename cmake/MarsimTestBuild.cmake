# How a GoogleTest source compiles (marsim_gtest, cmake/MarsimLayers.cmake,
# calls marsim_test_build on each test executable).
#
# 1. One precompiled <gtest/gtest.h> for every test executable: parsed once
#    a tree instead of once a test source (1.9 CPU-seconds a source at -O3,
#    2.6 under the sanitizers, measured on gtest 1.12 with GCC 12).
#      MARSIM_PRECOMPILE_HEADERS  AUTO (default): on unless a compiler
#                                 launcher is set (ccache caches no source
#                                 that uses a precompiled header unless its
#                                 sloppiness allows it, so under ccache the
#                                 header is left to ccache); ON; OFF.
#    marsim_gtest_pch builds it with the flags every test source gets
#    (GTest's, MARSIM_SOURCE_DIR, the options below); a test that defines
#    more macros (marsim_gtest DEFINES) still uses it, for gtest.h reads
#    none of them. GCC checks the header against each use (-Winvalid-pch)
#    and reads gtest.h itself when they differ, so no result depends on it.
# 2. In the sanitizer tree (MARSIM_SANITIZE) the test sources compile at
#    -O0; the libraries they test stay at the tree's -O1. The sanitizers
#    check every access of unoptimised code (none is optimised away), and a
#    test source's own code is the tests' bodies, not what they time or
#    load: memory_bus_test.cc took 5.9 CPU-seconds at -O0, 11.8 at -O1.
set(MARSIM_PRECOMPILE_HEADERS AUTO CACHE STRING
    "Precompile <gtest/gtest.h> for the tests: AUTO (on unless CMAKE_CXX_COMPILER_LAUNCHER is set), ON, OFF")
set_property(CACHE MARSIM_PRECOMPILE_HEADERS PROPERTY STRINGS AUTO ON OFF)
set(marsim_test_options)
if(MARSIM_SANITIZE)
  set(marsim_test_options -O0)
endif()
set(marsim_pch ${MARSIM_PRECOMPILE_HEADERS})
if(marsim_pch STREQUAL "AUTO")
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    set(marsim_pch OFF)
  else()
    set(marsim_pch ON)
  endif()
endif()
if(marsim_pch AND MARSIM_BUILD_TESTS)
  set(pch_source ${CMAKE_BINARY_DIR}/marsim_gtest_pch.cc)
  if(NOT EXISTS ${pch_source})
    file(WRITE ${pch_source} "// The precompiled <gtest/gtest.h> is this target's (cmake/MarsimTestBuild.cmake).\n")
  endif()
  add_library(marsim_gtest_pch STATIC ${pch_source})
  target_link_libraries(marsim_gtest_pch PRIVATE GTest::gtest)
  target_compile_definitions(marsim_gtest_pch PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}")
  target_compile_options(marsim_gtest_pch PRIVATE ${marsim_test_options})
  target_precompile_headers(marsim_gtest_pch PRIVATE <gtest/gtest.h>)
endif()

# marsim_test_build(TARGET): TARGET's sources compile as test sources.
function(marsim_test_build target)
  target_compile_options(${target} PRIVATE ${marsim_test_options})
  if(TARGET marsim_gtest_pch)
    target_precompile_headers(${target} REUSE_FROM marsim_gtest_pch)
  endif()
endfunction()
