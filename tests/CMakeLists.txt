# Labels: "unit" the in-process GoogleTest tests, "system"
# the multi-process tests, each inside a private network namespace
# (tests/lib.sh); "sanitize" the system tests the sanitizer build runs too
# (the hostile-bus and fault tests). scripts/test.sh --sanitize runs the
# "unit" and "sanitize" labels; everything else (the other system tests, the
# figures, the quick study, the install, the browser) runs in the normal
# build only.
set(sanitized_system_tests distributed_matches_solo drop_messages kill_process malformed_messages
    forged_ticks authenticated_run output_integrity stopped_participant atmosphere_queries
    launcher_killed replay secure_bus range_messages)
# Which tests start first: ctest runs those of the highest COST first. A
# fresh tree (CI's) has no cost data of an earlier run
# (Testing/Temporary/CTestCostData.txt), and ctest then starts the tests in
# the order they are declared: the longest started last and ran on alone
# while the other core idled (CI's sanitizer suite: authenticated_run, 33
# s, started 306th of 314). The costs are wall seconds of one -j2 run of
# each tree (21 December 2026, the larger of the two trees' figures); they
# order the tests and nothing else. view/ and python/ set their own.
set(system_test_costs authenticated_run 33 log_check 21 multi_host 21 forged_ticks 20
    distributed_matches_solo 20 kill_process 17 progress 15 output_integrity 14 log_fuzz 14
    drop_messages 13 endings 12 replay 11 run_options 9 secure_bus 8 malformed_messages 8)
foreach(t distributed_matches_solo repeat_identical drop_messages two_runs_at_once kill_process
          replay malformed_messages atmosphere_queries forged_ticks authenticated_run output_integrity
          launcher_killed stopped_participant netns_marker workshop_run log_check log_fuzz run_subset progress
          run_options fifth_participant secure_bus table_coverage
          endings range_messages multi_host)
  add_test(NAME system.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh)
  set(labels system)
  if(t IN_LIST sanitized_system_tests)
    list(APPEND labels sanitize)
  endif()
  set_tests_properties(system.${t} PROPERTIES ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}"
                       TIMEOUT 180 LABELS "${labels}")
endforeach()
while(system_test_costs)
  list(POP_FRONT system_test_costs t cost)
  set_tests_properties(system.${t} PROPERTIES COST ${cost})
endwhile()
# 300 marsim-log runs and 150 Python reads of damaged logs (slower under the sanitizers).
set_tests_properties(system.log_fuzz PROPERTIES TIMEOUT 600)

# scripts/setup.sh's configure options (Ninja, --run's trim and its undoing), with stand-ins for cmake.
add_test(NAME scripts.setup_options COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup_options.sh)
set_tests_properties(scripts.setup_options PROPERTIES TIMEOUT 60 LABELS system)

# The commented template scenario checks and flies, from anywhere (docs/scenarios.md).
add_test(NAME scenarios.template COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/template_scenario.sh)
set_tests_properties(scenarios.template PROPERTIES ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 120)

# The console summary says what the integrator did (docs/tools.md).
add_test(NAME console.summary COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/console_summary.sh)
set_tests_properties(console.summary PROPERTIES ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 120)

# -DMARSIM_BUILD_TESTS=OFF and -DMARSIM_BUILD_BENCHMARKS=OFF configure (docs/install.md).
add_test(NAME build.options COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build_options.sh)
set_tests_properties(build.options PROPERTIES TIMEOUT 300)

# scripts/plots.sh makes every figure of docs/figures.md.
add_test(NAME figures.plots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/figures.sh)
set_tests_properties(figures.plots PROPERTIES COST 27 ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 600)

# Every tool answers --help and --version (docs/tools.md).
add_test(NAME tools.help_version COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help_version.sh)
set_tests_properties(tools.help_version PROPERTIES
                     ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR};MARSIM_TEST_PREFIX=${MARSIM_TEST_PREFIX}"
                     TIMEOUT 300 FIXTURES_REQUIRED marsim_install)
# marsim-sweep: interrupted and resumed; locally and under mpirun (docs/sweeps.md).
set(sweep_tests sweep_resume)
if(MARSIM_HAVE_MPI)
  list(APPEND sweep_tests sweep_mpi)
endif()
foreach(t ${sweep_tests})
  add_test(NAME system.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh)
  set_tests_properties(system.${t} PROPERTIES ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}"
                       TIMEOUT 180 LABELS system)
endforeach()

add_executable(marsim-inject inject.cc)
target_link_libraries(marsim-inject PRIVATE marsim_lockstep marsim_lcmtypes marsim_version)
# A fifth process of a run, from the lockstep library alone (fifth_participant.sh).
add_executable(marsim-echo echo.cc)
target_link_libraries(marsim-echo PRIVATE marsim_lockstep marsim_version)

# Every include of another target declared directly, no back edges (docs/architecture.md).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME layers.include_graph COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/include_graph.py)
  # The check fails on a planted undeclared include, back edge and misdeclared visibility (each its own verdict).
  add_test(NAME layers.include_graph_planted COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/include_graph_planted.py)
  set_tests_properties(layers.include_graph_planted PROPERTIES TIMEOUT 60 LABELS unit)
  # No function over 80 lines, no main over 60 (scripts/function_lengths.py).
  add_test(NAME layers.function_lengths COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/function_lengths.py)
endif()

# summary.json against its JSON Schema (docs/summary.md), for every flight
# scenario and for flights that end off plan.
if(Python3_FOUND)
  add_test(NAME summary.schema COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/summary_schema.py
           $<TARGET_FILE:marsim-solo> ${CMAKE_SOURCE_DIR})
  set_tests_properties(summary.schema PROPERTIES TIMEOUT 120)
endif()

# docs/results.md is what scripts/results.py makes of docs/results/*.csv,
# byte for byte, and its quick form says it is one (docs/sweeps.md).
add_test(NAME study.results_chapter COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results_chapter.sh)
set_tests_properties(study.results_chapter PROPERTIES COST 20 ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 300
                     LABELS system)

# The shipped CSVs are the current binary's: 30 of their rows, over ten
# sweeps, flown again give the same digits (tests/results_refly.sh).
add_test(NAME study.results_refly COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results_refly.sh)
set_tests_properties(study.results_refly PROPERTIES COST 11 ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 300
                     LABELS system)

# The study in its quick form (3 values an axis): every table and figure is
# made and every case has its row (scripts/study.sh --quick, docs/sweeps.md).
if(Python3_EXECUTABLE)
  add_test(NAME study.quick COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/study.sh --quick ${CMAKE_BINARY_DIR}/study_quick)
  set_tests_properties(study.quick PROPERTIES COST 28 ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 900)
endif()
