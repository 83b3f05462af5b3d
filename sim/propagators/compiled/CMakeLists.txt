# The compiled Taylor kernels of the flight model: gen_kernels records the
# flight model's tapes and writes their recurrences as C++ (gen_kernels.cc,
# by the Taylor layer's emitter, sim/taylor/compiled/emit.h). The generated
# code needs only the Taylor engine's recurrences (marsim_taylor).
set(MARSIM_TSI_KERNEL_FILES 8)
# The instruction sets they are compiled for: MARSIM_ISAS (cmake/MarsimIsa.cmake).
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

# The generator sees the propagators' headers (the tape shapes) without
# linking them: marsim_propagators holds what it generates. Its kernels
# are built by marsim_kernels (sim/taylor/CMakeLists.txt).
add_executable(gen_kernels gen_kernels.cc)
target_include_directories(gen_kernels PRIVATE ${CMAKE_BINARY_DIR}/include/marsim_propagators)
target_link_libraries(gen_kernels PRIVATE marsim_constants marsim_model marsim_taylor marsim_rk Boost::headers)

set(kernel_args)
if(MARSIM_TSI_EXACT)
  list(APPEND kernel_args --exact)
endif()
marsim_kernels(marsim_tsi_kernels gen_kernels ${CMAKE_CURRENT_BINARY_DIR}/taylor_kernels ${MARSIM_TSI_KERNEL_FILES} ${kernel_args})
separate_arguments(kernel_flags UNIX_COMMAND "${MARSIM_TSI_KERNEL_FLAGS}")
set_source_files_properties(${marsim_tsi_kernels_sources} PROPERTIES COMPILE_OPTIONS "${kernel_flags}")
if(NOT "baseline" IN_LIST MARSIM_ISAS)
  set_target_properties(marsim_tsi_kernels PROPERTIES EXCLUDE_FROM_ALL ON)  # only its generated sources are used
endif()
# Each other ISA's kernels: the same generated sources, compiled with
# -march=ISA (objects for that ISA's copy of marsim_propagators,
# sim/propagators/CMakeLists.txt).
foreach(isa ${MARSIM_ISA_VARIANTS})
  marsim_isa_tag(${isa} tag)
  add_library(marsim_tsi_kernels_${tag} OBJECT ${marsim_tsi_kernels_sources})
  set_target_properties(marsim_tsi_kernels_${tag} PROPERTIES UNITY_BUILD OFF)
  target_compile_options(marsim_tsi_kernels_${tag} PRIVATE -march=${isa})
  target_link_libraries(marsim_tsi_kernels_${tag} PRIVATE marsim_taylor Boost::headers)
  add_dependencies(marsim_tsi_kernels_${tag} marsim_tsi_kernels_generated)
endforeach()
set_target_properties(marsim_tsi_kernels PROPERTIES EXPORT_NAME tsi_kernels)
install(TARGETS marsim_tsi_kernels EXPORT marsimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# The generator's transcription checked bit for bit: the same kernels in
# series.h's exact arithmetic, for compiled_kernels_test only
# (sim/propagators/CMakeLists.txt), built without optimisation
# (marsim_kernels).
if(MARSIM_BUILD_TESTS)
  marsim_kernels(marsim_kernels_exact gen_kernels ${CMAKE_CURRENT_BINARY_DIR}/taylor_kernels_exact 2 --exact --reference)
endif()
