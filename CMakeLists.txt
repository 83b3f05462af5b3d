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

# Tests (GoogleTest, CTest) and benchmarks are optional: OFF builds the
# tools and libraries without GTest or Google Benchmark.
option(MARSIM_BUILD_TESTS "Build the tests (needs GTest)" ON)
option(MARSIM_BUILD_BENCHMARKS "Build the benchmark tools (bench/)" ON)

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)  # summary.json (Debian: nlohmann-json3-dev)
if(MARSIM_BUILD_TESTS)
  # Without GoogleTest (scripts/setup.sh --run installs only what flying
  # needs) the tests are left out; scripts/test.sh installs libgtest-dev.
  find_package(GTest)
  if(NOT GTest_FOUND)
    message(STATUS "GoogleTest not found: the tests are not built (Debian: libgtest-dev)")
    set(MARSIM_BUILD_TESTS OFF)
  endif()
endif()
if(MARSIM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(LCM REQUIRED)
find_package(Sodium REQUIRED)  # libsodium-dev: message authentication (lockstep/auth.h)
include(GNUInstallDirs)
include(MarsimLayers)
include(MarsimPrebuiltKernels)  # -DMARSIM_KERNELS_PREBUILT: another tree's compiled Taylor kernels
include(MarsimIsa)  # MARSIM_ISAS: the instruction sets the propagators are built for
# libquadmath (the float128 reference): the compiler links it by name, from
# wherever its own version keeps it.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LIBRARIES quadmath)
check_cxx_source_compiles("#include <quadmath.h>
int main() { __float128 x = 2; return static_cast<int>(sqrtq(x)); }" MARSIM_HAVE_QUADMATH)
unset(CMAKE_REQUIRED_LIBRARIES)
if(NOT MARSIM_HAVE_QUADMATH)
  message(FATAL_ERROR "libquadmath not found: ${CMAKE_CXX_COMPILER} cannot link -lquadmath "
                      "(needed for the float128 reference)")
endif()
set(QUADMATH_LIBRARY quadmath)

if(MARSIM_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  # What tests share (testing/: whole text files and their lines), for
  # test executables only; not installed.
  set(marsim_testing_dir ${CMAKE_BINARY_DIR}/include/marsim_testing)
  file(MAKE_DIRECTORY ${marsim_testing_dir})
  if(NOT IS_SYMLINK ${marsim_testing_dir}/testing)
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/testing ${marsim_testing_dir}/testing SYMBOLIC)
  endif()
  add_library(marsim_testing INTERFACE)
  target_include_directories(marsim_testing INTERFACE ${marsim_testing_dir})
endif()

# Where the shipped data lives, for tests and default scenario paths.
set(MARSIM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# How test sources compile (cmake/MarsimTestBuild.cmake).
include(MarsimTestBuild)
# Where the install.prefix test fixture installs the build (cmake/MarsimInstall.cmake).
set(MARSIM_TEST_PREFIX ${CMAKE_BINARY_DIR}/test-prefix)
# Every executable in one place: build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# marsim/version.h: the project version and every tool's --version, --help.
set(marsim_version_dir ${CMAKE_BINARY_DIR}/include/marsim_version)
configure_file(cmake/version.h.in ${marsim_version_dir}/marsim/version.h @ONLY)
add_library(marsim_version INTERFACE)
target_include_directories(marsim_version INTERFACE $<BUILD_INTERFACE:${marsim_version_dir}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(marsim_version PROPERTIES EXPORT_NAME version)
install(TARGETS marsim_version EXPORT marsimTargets)
install(FILES ${marsim_version_dir}/marsim/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/marsim)

# The layers, lowest first (docs/architecture.md).
add_subdirectory(lcmtypes)
add_subdirectory(lockstep)
add_subdirectory(sim/constants)  # below the atmosphere and the model
add_subdirectory(sim/text)  # numbers and JSON as text, below every writer
add_subdirectory(atmosphere)
add_subdirectory(sim)
add_subdirectory(guidance)
# The timing protocol (bench/timing: no model, no dependencies): the
# benchmarks and marsim-sweep --timing interleaved share it.
add_subdirectory(bench/timing)
add_subdirectory(study)
add_subdirectory(logger)
add_subdirectory(apps)
if(MARSIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MARSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# Python types and log reader (docs/python.md), the live view (docs/view.md).
add_subdirectory(python)
add_subdirectory(view)
# The Java types for lcm-spy (docs/tools.md).
add_subdirectory(java)

# cmake --install build --prefix P (docs/install.md).
include(cmake/MarsimInstall.cmake)
# What the sanitizer tree leaves out of its build (cmake/MarsimSanitizerScope.cmake).
include(MarsimSanitizerScope)
