# The Taylor engine: recording a right-hand side as a tape, the table of
# its operations and their recurrences, step control, and the emitter that
# writes a tape as a compiled kernel. Generic: knows no model.
marsim_library(marsim_taylor sim/taylor INTERFACE)

# marsim_kernels(TARGET GENERATOR DIR FILES [ARGS...]): the kernels a
# generator (an executable that records its tapes and writes them with
# compiled/emit.h: GENERATOR DIR FILES ARGS...) writes into DIR, built as
# the static library TARGET; their sources in TARGET_sources.
function(marsim_kernels target generator dir files)
  if(MARSIM_KERNELS_PREBUILT)  # another tree's objects (cmake/MarsimPrebuiltKernels.cmake)
    marsim_prebuilt_kernels(${target} ${generator} ${dir} ${files})
    return()
  endif()
  set(sources ${dir}/kernels.cc)
  math(EXPR last "${files} - 1")
  foreach(i RANGE ${last})
    list(APPEND sources ${dir}/kernels_${i}.cc)
  endforeach()
  add_custom_command(
    OUTPUT ${sources}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
    COMMAND ${generator} ${dir} ${files} ${ARGN}
    DEPENDS ${generator}
    COMMENT "Generating the compiled Taylor kernels of ${generator} ${ARGN}"
    VERBATIM)
  add_library(${target} STATIC ${sources})
  # The generation as a target of its own, so that other targets compiling
  # these sources (the ISA copies, cmake/MarsimIsa.cmake) wait for it
  # instead of running it again beside it (Makefile generators).
  add_custom_target(${target}_generated DEPENDS ${sources})
  add_dependencies(${target} ${target}_generated)
  # Never one unity source (setup.sh --run builds the rest unity): the
  # kernel files are split so that the cores compile them side by side.
  set_target_properties(${target} PROPERTIES UNITY_BUILD OFF)
  target_link_libraries(${target} PRIVATE marsim_taylor Boost::headers)
  # Exact kernels (for the tests) without optimisation: quick to build, and
  # IEEE double arithmetic is the same at any level; outside UBSan's checks
  # under the sanitizers. A caller may set other options after this.
  if("--exact" IN_LIST ARGN)
    set(exact_flags -O0)
    if(MARSIM_SANITIZE)
      list(APPEND exact_flags -fno-sanitize=undefined)
    endif()
    set_source_files_properties(${sources} PROPERTIES COMPILE_OPTIONS "${exact_flags}")
  endif()
  set(${target}_sources ${sources} PARENT_SCOPE)
endfunction()

# The table of operations' own kernels: every operation's case
# (test/op_cases.h) generated fast and exact, for recurrences_test. Small
# (one kernel of some 40 nodes).
if(MARSIM_BUILD_TESTS)
  add_executable(gen_op_kernels test/gen_op_kernels.cc)
  target_link_libraries(gen_op_kernels PRIVATE marsim_taylor)
  # Not a tool of build/bin (tests/help_version.sh checks those).
  set_target_properties(gen_op_kernels PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  marsim_kernels(marsim_op_kernels gen_op_kernels ${CMAKE_CURRENT_BINARY_DIR}/op_kernels 1)
  marsim_kernels(marsim_op_kernels_exact gen_op_kernels ${CMAKE_CURRENT_BINARY_DIR}/op_kernels_exact 1 --exact)
endif()
marsim_gtest(recurrences_test test/recurrences_test.cc DEPENDS marsim_taylor marsim_op_kernels marsim_op_kernels_exact)
