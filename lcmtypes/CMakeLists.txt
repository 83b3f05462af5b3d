# The message types: only the .lcm definitions here; lcm-gen writes the C++
# headers into the build (include "marsim/<type>.hpp").
file(GLOB MARSIM_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/include)
set(headers)
foreach(f ${MARSIM_LCM_FILES})
  get_filename_component(name ${f} NAME_WE)
  list(APPEND headers ${gen_dir}/marsim/${name}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${LCM_GEN_EXECUTABLE} --cpp --cpp-std c++11 --cpp-hpath ${gen_dir} ${MARSIM_LCM_FILES}
  DEPENDS ${MARSIM_LCM_FILES}
  COMMENT "lcm-gen: marsim message types")
add_custom_target(marsim_lcmtypes_gen DEPENDS ${headers})
add_library(marsim_lcmtypes INTERFACE)
add_dependencies(marsim_lcmtypes marsim_lcmtypes_gen)
target_include_directories(marsim_lcmtypes SYSTEM INTERFACE $<BUILD_INTERFACE:${gen_dir}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(marsim_lcmtypes INTERFACE LCM::lcm)
set(MARSIM_LCMTYPES_GEN_DIR ${gen_dir} CACHE INTERNAL "the generated C++ message headers")
# Installed: the generated headers (include/marsim/*.hpp) and the .lcm files.
set_target_properties(marsim_lcmtypes PROPERTIES EXPORT_NAME lcmtypes)
install(TARGETS marsim_lcmtypes EXPORT marsimTargets)
install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/marsim)
install(FILES ${MARSIM_LCM_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/marsim/lcmtypes)
