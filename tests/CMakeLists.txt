# Multi-process tests: each runs all processes inside a private network
# namespace (tests/lib.sh).
foreach(t distributed_matches_solo repeat_identical drop_messages two_runs_at_once kill_process
          replay malformed_messages atmosphere_queries)
  add_test(NAME system.${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh)
  set_tests_properties(system.${t} PROPERTIES ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}"
                       TIMEOUT 180 LABELS system)
endforeach()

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
target_link_libraries(marsim-inject PRIVATE marsim_lockstep)

# The libraries' include graph has no back edges (docs/architecture.md).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME layers.include_graph COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/include_graph.py)
endif()

# The study in its quick form (3 values an axis): every table and figure is
# made and every case has its row (scripts/study.sh --quick, docs/sweeps.md).
find_program(GNUPLOT gnuplot)
if(GNUPLOT AND Python3_EXECUTABLE)
  add_test(NAME study.quick COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/study.sh --quick ${CMAKE_BINARY_DIR}/study_quick)
  set_tests_properties(study.quick PROPERTIES ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR}" TIMEOUT 180)
endif()
