# The ensemble mode (ensemble.h): flights in the lanes of a vector register,
# each on its own stack (fiber.h), their Taylor sweeps batched through lane
# kernels. The lane kernels are the flight's kernels over lanes
# (gen_kernels --lanes, the same tapes and emitter), built here and not in
# marsim_propagators, so that only what flies ensembles (marsim-sweep, its
# tests and benchmark) compiles them.
#
# They are built for x86-64-v3 only (4 lanes of doubles in one AVX2
# register), as a copy of their own, compiled with the scalar kernels'
# flags and -march=x86-64-v3 so that they contract their multiply-adds
# into FMAs as that ISA's scalar kernels do, their symbols renamed
# (cmake/MarsimIsa.cmake) with the entry marsim_lane_entry_x86_64_v3
# (lane_entry.cc). Only the gimbal mode's kernels (what the sweeps fly) to
# order 15 (the order rule's at the scenarios' 1e-12); other kernels and
# orders, and flights at another ISA, fly alone inside an ensemble (bit for
# bit as alone, trivially). None in the sanitizer tree (lanes_test checks
# the alone path there) or the exact build (its scalar kernels are
# series.h's arithmetic, not the lane recurrences').
set(MARSIM_LANE_KERNEL_FILES 4)
set(MARSIM_LANE_MAX_ORDER 15)
set(lane_isas)
if(NOT MARSIM_SANITIZE AND NOT MARSIM_TSI_EXACT AND "x86-64-v3" IN_LIST MARSIM_ISAS)
  set(lane_isas x86-64-v3)
endif()

marsim_library(marsim_ensemble sim/ensemble SOURCES fiber.cc ensemble.cc
               DEPENDS PRIVATE marsim_propagators marsim_taylor)
if(lane_isas)
  marsim_kernels(marsim_lane_kernels gen_kernels ${CMAKE_CURRENT_BINARY_DIR}/lane_kernels ${MARSIM_LANE_KERNEL_FILES}
                 --lanes ${MARSIM_LANE_MAX_ORDER})
  set_target_properties(marsim_lane_kernels PROPERTIES EXCLUDE_FROM_ALL ON)  # only its generated sources are used
  separate_arguments(lane_kernel_flags UNIX_COMMAND "${MARSIM_TSI_KERNEL_FLAGS}")
  set_source_files_properties(${marsim_lane_kernels_sources} PROPERTIES COMPILE_OPTIONS "${lane_kernel_flags}")
  foreach(isa ${lane_isas})
    marsim_isa_tag(${isa} tag)
    add_library(marsim_lane_kernels_${tag} OBJECT ${marsim_lane_kernels_sources} lane_entry.cc)
    set_target_properties(marsim_lane_kernels_${tag} PROPERTIES UNITY_BUILD OFF)
    target_compile_options(marsim_lane_kernels_${tag} PRIVATE -march=${isa})
    target_compile_definitions(marsim_lane_kernels_${tag} PRIVATE MARSIM_ISA_VARIANT=${tag}
                               MARSIM_ISA_VARIANT_NAME="${isa}")
    target_link_libraries(marsim_lane_kernels_${tag} PRIVATE marsim_taylor Boost::headers)
    add_dependencies(marsim_lane_kernels_${tag} marsim_lane_kernels_generated)
    marsim_isa_copy(marsim_ensemble ${isa} OBJECTS marsim_lane_kernels_${tag} ENTRY marsim_lane_entry_${tag})
  endforeach()
endif()
marsim_gtest(lanes_test test/lanes_test.cc DEPENDS marsim_ensemble marsim_study marsim_flight marsim_propagators marsim_scenario marsim_isa)
