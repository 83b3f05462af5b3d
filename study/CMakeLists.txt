# Sweeps and the study (docs/sweeps.md): a sweep file's cases flown in this
# process on a thread pool, or over MPI ranks when Boost.MPI is found (MPI
# stays optional: without it marsim-sweep runs on one machine).
find_package(MPI QUIET COMPONENTS CXX)
find_package(Boost 1.74 QUIET COMPONENTS mpi serialization)
set(study_sources sweep_file.cc nominal.cc cases.cc ended_by.cc run_case.cc csv_file.cc engine.cc dispersion.cc inputs.cc)
if(MPI_CXX_FOUND AND Boost_MPI_FOUND)
  message(STATUS "marsim-sweep: MPI found (Boost.MPI): mpirun -np N marsim-sweep")
  list(APPEND study_sources mpi_sweep.cc)
endif()
marsim_library(marsim_study study SOURCES ${study_sources}
               DEPENDS PRIVATE marsim_guidance PUBLIC marsim_flight marsim_scenario PRIVATE marsim_propagators
                       PUBLIC marsim_model PRIVATE marsim_atmosphere marsim_text marsim_timing marsim_ensemble)
# PUBLIC: sweep_file.h, run_case.h and ended_by.h take an Ini, FlightSetup, RunResult and the model.
# The result file records the instruction set the cases fly in and whether
# the Taylor kernels are exact (study/inputs.h): rows flown otherwise are refused by --resume.
target_compile_definitions(marsim_study PRIVATE MARSIM_SWEEP_TSI_EXACT=$<BOOL:${MARSIM_TSI_EXACT}>)
target_link_libraries(marsim_study PRIVATE marsim_isa)
if(MPI_CXX_FOUND AND Boost_MPI_FOUND)
  target_link_libraries(marsim_study PRIVATE Boost::mpi Boost::serialization MPI::MPI_CXX)  # mpi_sweep.cc only
  # PUBLIC: marsim-sweep includes study/mpi_sweep.h only when the library has it.
  target_compile_definitions(marsim_study PUBLIC MARSIM_HAVE_MPI=1)
  set(MARSIM_HAVE_MPI ON PARENT_SCOPE)
endif()
marsim_gtest(study_test test/study_test.cc DEPENDS marsim_study marsim_guidance marsim_flight marsim_scenario)
marsim_gtest(ended_by_test test/ended_by_test.cc DEPENDS marsim_study)
marsim_gtest(engine_timing_test test/engine_timing_test.cc DEPENDS marsim_study)
