# Integrators of the flight model behind one interface: TSI (interpreted,
# or compiled kernels generated at build time), Runge-Kutta.

# The compiled Taylor kernels: gen_kernels records the flight model's tapes
# and writes their recurrences as C++ (gen/gen_kernels.cc). The generated
# code needs only the Taylor engine's recurrences (marsim_taylor).
set(MARSIM_TSI_KERNEL_FILES 8)
set(MARSIM_TSI_ISA "" CACHE STRING
    "Instruction set the generated Taylor kernels are compiled for (-march=...), e.g. x86-64-v3 for FMA and AVX2; empty: the compiler's default")
# No debug information for the generated code: its straight-line functions
# exceed GCC's variable-tracking limits and only slow the build (-g builds).
# Under the sanitizers -O1: instrumented, each kernel file took GCC about
# 3 minutes at -O2 (most of CI's sanitizer build); the tests there check
# memory and behaviour, not speed.
# Under UBSan's checks as well a kernel file took 63 s of CPU (ASan alone
# 29 s, neither 13 s; kernels_2.cc, orders 1-20): the generated code is
# double arithmetic on arrays with no integer arithmetic for UBSan to check,
# so the sanitizer build compiled it under AddressSanitizer only; it now
# compiles it under neither (13 s a file instead of 29 s, about 2 CPU-minutes
# of CI's 20): the kernels index fixed-size coefficient arrays by constants
# the generator writes, and they are held bit for bit to series.h's exact
# arithmetic and to the interpreter (compiled_kernels_test, normal tree).
# Everything that calls them, and all hand-written code, stays instrumented.
if(MARSIM_SANITIZE)
  set(marsim_default_kernel_flags "-O1 -g0 -fno-sanitize=address,undefined")
else()
  set(marsim_default_kernel_flags "-O2 -g0")
endif()
set(MARSIM_TSI_KERNEL_FLAGS "${marsim_default_kernel_flags}" CACHE STRING "Optimisation flags of the generated Taylor kernels")
option(MARSIM_TSI_EXACT "Generated kernels in series.h's exact arithmetic (bit for bit the interpreter's without FMA)" OFF)

# The generator sees this library's headers (the tape shapes) without
# linking it: the library holds what it generates.
add_executable(gen_kernels gen/gen_kernels.cc)
target_include_directories(gen_kernels PRIVATE ${CMAKE_BINARY_DIR}/include/marsim_propagators)
target_link_libraries(gen_kernels PRIVATE marsim_constants marsim_model marsim_taylor marsim_rk Boost::headers)

# marsim_kernels(TARGET DIR FILES [--exact]): generate and build a kernel library.
function(marsim_kernels target dir files)
  set(sources ${dir}/kernels.cc)
  math(EXPR last "${files} - 1")
  foreach(i RANGE ${last})
    list(APPEND sources ${dir}/kernels_${i}.cc)
  endforeach()
  add_custom_command(
    OUTPUT ${sources}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
    COMMAND gen_kernels ${dir} ${files} ${ARGN}
    DEPENDS gen_kernels
    COMMENT "Generating the compiled Taylor kernels ${ARGN}"
    VERBATIM)
  add_library(${target} STATIC ${sources})
  target_link_libraries(${target} PRIVATE marsim_taylor Boost::headers)
  set(${target}_sources ${sources} PARENT_SCOPE)
endfunction()

set(kernel_args)
if(MARSIM_TSI_EXACT)
  list(APPEND kernel_args --exact)
endif()
marsim_kernels(marsim_tsi_kernels ${CMAKE_CURRENT_BINARY_DIR}/taylor_kernels ${MARSIM_TSI_KERNEL_FILES} ${kernel_args})
separate_arguments(kernel_flags UNIX_COMMAND "${MARSIM_TSI_KERNEL_FLAGS}")
if(MARSIM_TSI_ISA)
  list(APPEND kernel_flags -march=${MARSIM_TSI_ISA})
endif()
set_source_files_properties(${marsim_tsi_kernels_sources} PROPERTIES COMPILE_OPTIONS "${kernel_flags}")
set_target_properties(marsim_tsi_kernels PROPERTIES EXPORT_NAME tsi_kernels)
install(TARGETS marsim_tsi_kernels EXPORT marsimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

marsim_library(marsim_propagators sim/propagators
               SOURCES rk_propagator.cc rk_dense.cc make_propagator.cc compiled/flight_series.cc
               DEPENDS PUBLIC marsim_model PRIVATE marsim_constants PUBLIC marsim_taylor marsim_rk PRIVATE marsim_tsi_kernels PUBLIC Boost::headers ${QUADMATH_LIBRARY})
# PUBLIC: the headers hold the model, the Taylor engine's tapes and step rules, the Runge-Kutta tableaux
# and float128 (Boost.Multiprecision, libquadmath); the kernels and constants only in the .cc files.

# The generator's transcription checked bit for bit: the same kernels in
# series.h's exact arithmetic, for compiled_kernels_test only. Built without
# optimisation (quick; IEEE double arithmetic is the same at any level).
if(MARSIM_BUILD_TESTS)
  marsim_kernels(marsim_kernels_exact ${CMAKE_CURRENT_BINARY_DIR}/taylor_kernels_exact 2 --exact)
  set(exact_flags -O0)
  if(MARSIM_SANITIZE)
    list(APPEND exact_flags -fno-sanitize=undefined)
  endif()
  set_source_files_properties(${marsim_kernels_exact_sources} PROPERTIES COMPILE_OPTIONS "${exact_flags}")
  marsim_gtest(compiled_kernels_test test/compiled_kernels_test.cc DEPENDS marsim_flight marsim_kernels_exact marsim_propagators)
endif()
marsim_gtest(rk_knots_test test/rk_knots_test.cc DEPENDS marsim_flight marsim_propagators)
marsim_gtest(rk_dense_test test/rk_dense_test.cc DEPENDS marsim_flight marsim_propagators)
