# The sanitizer tree (-DMARSIM_SANITIZE=ON) runs the tests labelled unit
# and sanitize (scripts/test.sh --sanitize, tests/CMakeLists.txt). These
# targets serve no test of either label (the three fuzz and command-line
# GoogleTest executables carry no label: they run in the normal tree only;
# no test of the two labels runs marsim-sweep), so the sanitizer tree leaves
# them out of its default build; cmake --build TREE --target NAME still
# builds one. That saves 90 CPU-s of compiling under the sanitizers
# (user+sys by /usr/bin/time: table_fuzz_test.cc 34.4, scenario_fuzz_test.cc
# 32.7, marsim_sweep.cc 13.9, cli_test.cc 8.6) and their links. CTest lists an unbuilt test executable as NAME_NOT_BUILT,
# unlabelled, so the label filter never selects it.
# dispersion_fit_test too: its independent solves (Eigen's SVD) took 126 s
# to compile there and its refit comparison 26 s to run (a CI dry run, the
# sanitizer tree's .ninja_log and ctest, 21 December 2026), the most of any
# file; the code it checks (atmosphere/dispersion_fit.cc) still runs under
# the sanitizers in atmosphere_cache_test's dispersed flights.
if(MARSIM_SANITIZE)
  foreach(target table_fuzz_test atmosphere_cli_test scenario_fuzz_test marsim-sweep dispersion_fit_test)
    if(TARGET ${target})
      set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL ON)
    endif()
  endforeach()
endif()
