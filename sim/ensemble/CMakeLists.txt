# The ensemble mode (ensemble.h): flights in the lanes of a vector register,
# each on its own stack (fiber.h), their Taylor sweeps batched through lane
# kernels. The lane kernels are the flight's kernels over lanes
# (gen_kernels --lanes, the same tapes and emitter), built here and not in
# marsim_propagators, so that only what flies ensembles (marsim-sweep, its
# tests and benchmark) compiles them; with the same flags as the scalar
# kernels (MARSIM_TSI_KERNEL_FLAGS, MARSIM_TSI_ISA), so that both associate
# and contract alike.
set(MARSIM_LANE_KERNEL_FILES 8)
marsim_kernels(marsim_lane_kernels gen_kernels ${CMAKE_CURRENT_BINARY_DIR}/lane_kernels ${MARSIM_LANE_KERNEL_FILES}
               --lanes 20)
# The scalar kernels' own options, as sim/propagators/compiled set them
# (none to copy when the kernels are another tree's objects).
get_source_file_property(lane_kernel_flags ${CMAKE_BINARY_DIR}/sim/propagators/compiled/taylor_kernels/kernels_0.cc
                         DIRECTORY ${CMAKE_SOURCE_DIR}/sim/propagators/compiled COMPILE_OPTIONS)
if(lane_kernel_flags)
  set_source_files_properties(${marsim_lane_kernels_sources} PROPERTIES COMPILE_OPTIONS "${lane_kernel_flags}")
endif()
set_target_properties(marsim_lane_kernels PROPERTIES EXPORT_NAME lane_kernels)
install(TARGETS marsim_lane_kernels EXPORT marsimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

marsim_library(marsim_ensemble sim/ensemble SOURCES fiber.cc ensemble.cc
               DEPENDS PRIVATE marsim_propagators marsim_taylor marsim_lane_kernels)
marsim_gtest(lanes_test test/lanes_test.cc DEPENDS marsim_ensemble marsim_study marsim_flight marsim_propagators marsim_scenario)
