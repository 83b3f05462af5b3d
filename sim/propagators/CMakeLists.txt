# Integrators of the flight model behind one interface: TSI (interpreted,
# or compiled kernels generated at build time), Runge-Kutta.

# The compiled Taylor kernels: their generator, the kernel libraries and
# their options (compiled/CMakeLists.txt).
add_subdirectory(compiled)

# The sources compiled once per instruction set (MARSIM_ISAS): the code a
# flight spends its time in, Runge-Kutta and TSI alike (cmake/MarsimIsa.cmake).
set(isa_sources rk_propagator.cc rk_dense.cc make_propagator.cc compiled/flight_series.cc)
set(kernels marsim_tsi_kernels)
if(NOT "baseline" IN_LIST MARSIM_ISAS)
  set(kernels)
endif()
marsim_library(marsim_propagators sim/propagators
               SOURCES ${isa_sources} isa_dispatch.cc compiled/series_scheduler.cc
               DEPENDS PUBLIC marsim_model PRIVATE marsim_constants PUBLIC marsim_taylor marsim_rk PRIVATE marsim_isa ${kernels} PUBLIC Boost::headers ${QUADMATH_LIBRARY})
if(NOT kernels)
  target_compile_definitions(marsim_propagators PRIVATE MARSIM_NO_BASELINE_KERNELS)
endif()
foreach(isa ${MARSIM_ISA_VARIANTS})
  marsim_isa_tag(${isa} tag)
  add_library(marsim_propagators_${tag} OBJECT ${isa_sources})
  target_include_directories(marsim_propagators_${tag} PRIVATE ${CMAKE_BINARY_DIR}/include/marsim_propagators)
  target_link_libraries(marsim_propagators_${tag} PRIVATE marsim_model marsim_constants marsim_taylor marsim_rk marsim_isa Boost::headers)
  target_compile_options(marsim_propagators_${tag} PRIVATE -march=${isa})
  target_compile_definitions(marsim_propagators_${tag} PRIVATE MARSIM_ISA_VARIANT=${tag} MARSIM_ISA_VARIANT_NAME="${isa}")
  marsim_isa_copy(marsim_propagators ${isa} OBJECTS marsim_propagators_${tag} marsim_tsi_kernels_${tag})
endforeach()
# PUBLIC: the headers hold the model, the Taylor engine's tapes and step rules, the Runge-Kutta tableaux
# and float128 (Boost.Multiprecision, libquadmath); the kernels and constants only in the .cc files.

if(MARSIM_BUILD_TESTS)
  marsim_gtest(compiled_kernels_test compiled/test/compiled_kernels_test.cc DEPENDS marsim_flight marsim_kernels_exact marsim_propagators marsim_taylor marsim_isa
               DEFINES MARSIM_TEST_TSI_EXACT=$<BOOL:${MARSIM_TSI_EXACT}>)
endif()
marsim_gtest(rk_knots_test test/rk_knots_test.cc DEPENDS marsim_flight marsim_propagators)
marsim_gtest(rk_dense_test test/rk_dense_test.cc DEPENDS marsim_flight marsim_propagators)
marsim_gtest(tsi_flat_drag_test test/tsi_flat_drag_test.cc DEPENDS marsim_flight marsim_propagators)
# Each ISA's copy flies its ISA's flights and agrees with the others (cmake/MarsimIsa.cmake).
marsim_gtest(isa_copies_test test/isa_copies_test.cc DEPENDS marsim_flight marsim_propagators marsim_isa)
# The exact build's kernels land where the flights call them (compiled/test/exact_namespace.cmake).
if(MARSIM_BUILD_TESTS AND NOT MARSIM_KERNELS_PREBUILT)
  add_test(NAME propagators.exact_kernels_namespace
           COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:gen_kernels> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/exact_namespace
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/compiled/test/exact_namespace.cmake)
  set_tests_properties(propagators.exact_kernels_namespace PROPERTIES LABELS unit TIMEOUT 120)
endif()
# The copies' symbols: none shared with the baseline but non-inline ones (the ODR check, nm).
if(MARSIM_BUILD_TESTS)
  foreach(isa ${MARSIM_ISA_VARIANTS})
    marsim_isa_tag(${isa} tag)
    add_test(NAME propagators.isa_symbols_${tag}
             COMMAND ${CMAKE_COMMAND} -DCOPY=${CMAKE_CURRENT_BINARY_DIR}/isa_${tag}/marsim_propagators_${tag}.o
                     -DPREFIX=marsim_${tag}. -DKEEP=marsim_isa_entry_${tag} -DEXE=$<TARGET_FILE:isa_copies_test>
                     -DNM=${CMAKE_NM} -P ${CMAKE_CURRENT_SOURCE_DIR}/test/isa_symbols.cmake)
    set_tests_properties(propagators.isa_symbols_${tag} PROPERTIES LABELS unit TIMEOUT 120)
    # Its start-up code runs on every CPU, before the ISA is chosen: baseline only.
    add_test(NAME propagators.isa_startup_${tag}
             COMMAND ${CMAKE_COMMAND} -DCOPY=${CMAKE_CURRENT_BINARY_DIR}/isa_${tag}/marsim_propagators_${tag}.o
                     -DPREFIX=marsim_${tag}. -DOBJDUMP=${CMAKE_OBJDUMP} -P ${CMAKE_CURRENT_SOURCE_DIR}/test/isa_startup.cmake)
    set_tests_properties(propagators.isa_startup_${tag} PROPERTIES LABELS unit TIMEOUT 60)
  endforeach()
endif()
