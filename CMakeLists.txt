cmake_minimum_required(VERSION 3.18)
project(marsim VERSION 0.1 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# GNU extensions: boost::multiprecision::float128 needs __float128.
set(CMAKE_CXX_EXTENSIONS ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-psabi)

# AddressSanitizer and UndefinedBehaviorSanitizer for the whole tree
# (scripts/test.sh --sanitize builds a second tree with this on). Any report
# ends the process with an error, so a test that triggers one fails.
option(MARSIM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(MARSIM_SANITIZE)
  set(marsim_sanitize_flags -fsanitize=address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
  add_compile_options(${marsim_sanitize_flags})
  add_link_options(${marsim_sanitize_flags})
endif()

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(LCM REQUIRED)
include(MarsimLayers)
find_library(QUADMATH_LIBRARY NAMES quadmath libquadmath.so.0
             PATHS /usr/lib/gcc/x86_64-linux-gnu/12 /usr/lib/x86_64-linux-gnu)
if(NOT QUADMATH_LIBRARY)
  message(FATAL_ERROR "libquadmath not found (needed for the float128 reference)")
endif()

enable_testing()
include(GoogleTest)

# Where the shipped data lives, for tests and default scenario paths.
set(MARSIM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# Every executable in one place: build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The layers, lowest first (docs/architecture.md).
add_subdirectory(lcmtypes)
add_subdirectory(lockstep)
add_subdirectory(atmosphere)
add_subdirectory(sim)
add_subdirectory(guidance)
add_subdirectory(study)
add_subdirectory(logger)
add_subdirectory(apps)
add_subdirectory(bench)
add_subdirectory(tests)
# Python types and log reader (docs/python.md), the live view (docs/view.md).
add_subdirectory(python)
add_subdirectory(view)
