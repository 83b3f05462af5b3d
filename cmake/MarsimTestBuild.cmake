# One precompiled GoogleTest header for every test executable
# (marsim_gtest, cmake/MarsimLayers.cmake): <gtest/gtest.h> is parsed once
# a tree instead of once a test source (about 1.9 CPU-seconds a source at
# -O3, 2.6 under the sanitizers, measured on gtest 1.12 with GCC 12).
#
#   MARSIM_PRECOMPILE_HEADERS  AUTO (default): on unless a compiler
#                              launcher is set (ccache caches no source
#                              that uses a precompiled header unless its
#                              sloppiness allows it, so under ccache the
#                              header is left to ccache); ON; OFF.
#
# The header is built by marsim_gtest_pch with the flags every test source
# gets (GTest's, MARSIM_SOURCE_DIR); a test that defines more macros
# (marsim_gtest DEFINES) still uses it, for gtest.h reads none of them.
# GCC checks the header against each use (-Winvalid-pch) and reads
# gtest.h itself when they differ, so the result never depends on it.
set(MARSIM_PRECOMPILE_HEADERS AUTO CACHE STRING
    "Precompile <gtest/gtest.h> for the tests: AUTO (on unless CMAKE_CXX_COMPILER_LAUNCHER is set), ON, OFF")
set_property(CACHE MARSIM_PRECOMPILE_HEADERS PROPERTY STRINGS AUTO ON OFF)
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
    file(WRITE ${pch_source} "// The precompiled <gtest/gtest.h> is this target's (cmake/MarsimPch.cmake).\n")
  endif()
  add_library(marsim_gtest_pch STATIC ${pch_source})
  target_link_libraries(marsim_gtest_pch PRIVATE GTest::gtest)
  target_compile_definitions(marsim_gtest_pch PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}")
  target_precompile_headers(marsim_gtest_pch PRIVATE <gtest/gtest.h>)
endif()

# marsim_use_gtest_pch(TARGET): TARGET's sources use the precompiled header.
function(marsim_use_gtest_pch target)
  if(TARGET marsim_gtest_pch)
    target_precompile_headers(${target} REUSE_FROM marsim_gtest_pch)
  endif()
endfunction()
