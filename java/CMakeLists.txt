# The message types for Java (lcm-spy and other LCM Java tools): lcm-gen
# --java, javac against liblcm-java's lcm.jar, one jar,
# build/java/marsim_types.jar (docs/tools.md). Optional: on when a JDK and
# lcm.jar are found (scripts/setup.sh installs both).
find_package(Java 11 COMPONENTS Development QUIET)
find_file(MARSIM_LCM_JAR lcm.jar PATHS /usr/share/java /usr/local/share/java
          DOC "liblcm-java's lcm.jar (Debian: liblcm-java)")
# AUTO (the default) decides at every configure, so a JDK installed after
# the first configure is picked up; ON insists, OFF never builds it.
set(MARSIM_BUILD_JAVA AUTO CACHE STRING "Build the Java message types jar: AUTO (when a JDK and liblcm-java are found), ON, OFF")
set_property(CACHE MARSIM_BUILD_JAVA PROPERTY STRINGS AUTO ON OFF)
if(MARSIM_BUILD_JAVA STREQUAL "AUTO")
  if(NOT Java_FOUND OR NOT MARSIM_LCM_JAR)
    message(STATUS "marsim: no Java types jar (JDK: ${Java_FOUND}, lcm.jar: ${MARSIM_LCM_JAR})")
    return()
  endif()
elseif(NOT MARSIM_BUILD_JAVA)
  return()
endif()
if(NOT Java_FOUND OR NOT MARSIM_LCM_JAR)
  message(FATAL_ERROR "MARSIM_BUILD_JAVA=ON needs a JDK (javac, jar) and lcm.jar "
                      "(apt-get install default-jdk-headless liblcm-java)")
endif()

file(GLOB lcm_files CONFIGURE_DEPENDS ${MARSIM_SOURCE_DIR}/lcmtypes/*.lcm)
set(java_dir ${CMAKE_CURRENT_BINARY_DIR})
set(java_sources)
foreach(f ${lcm_files})
  get_filename_component(name ${f} NAME_WE)
  list(APPEND java_sources ${java_dir}/src/marsim/${name}.java)
endforeach()
set(MARSIM_TYPES_JAR ${java_dir}/marsim_types.jar CACHE INTERNAL "the Java message types")
add_custom_command(
  OUTPUT ${MARSIM_TYPES_JAR}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_dir}/src ${java_dir}/classes
  COMMAND ${CMAKE_COMMAND} -E make_directory ${java_dir}/src ${java_dir}/classes
  COMMAND ${LCM_GEN_EXECUTABLE} --java --jpath ${java_dir}/src ${lcm_files}
  COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -encoding UTF-8 -cp ${MARSIM_LCM_JAR}
          -d ${java_dir}/classes ${java_sources}
  COMMAND ${Java_JAR_EXECUTABLE} cf ${MARSIM_TYPES_JAR} -C ${java_dir}/classes marsim
  DEPENDS ${lcm_files}
  COMMENT "lcm-gen --java, javac, jar: marsim_types.jar"
  VERBATIM)
add_custom_target(marsim_java ALL DEPENDS ${MARSIM_TYPES_JAR})
install(FILES ${MARSIM_TYPES_JAR} DESTINATION ${CMAKE_INSTALL_DATADIR}/java)

if(NOT MARSIM_BUILD_TESTS)
  return()
endif()
# A headless Java program reads a real run's log with lcm.logging.Log and
# decodes every event with the jar's classes.
set(decode_class ${java_dir}/test/DecodeLog.class)
add_custom_command(
  OUTPUT ${decode_class}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${java_dir}/test
  COMMAND ${Java_JAVAC_EXECUTABLE} -encoding UTF-8 -cp ${MARSIM_LCM_JAR}:${MARSIM_TYPES_JAR}
          -d ${java_dir}/test ${CMAKE_CURRENT_SOURCE_DIR}/test/DecodeLog.java
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/DecodeLog.java ${MARSIM_TYPES_JAR}
  COMMENT "javac DecodeLog"
  VERBATIM)
add_custom_target(marsim_java_test ALL DEPENDS ${decode_class})
# The jar first: both targets name it, and make -j would otherwise run its
# command in each at once (one's rm -rf under the other's jar: "no such file").
add_dependencies(marsim_java_test marsim_java)
add_test(NAME java.decode_log COMMAND bash ${MARSIM_SOURCE_DIR}/tests/java_types.sh)
set_tests_properties(java.decode_log PROPERTIES
  ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR};MARSIM_LCM_JAR=${MARSIM_LCM_JAR};MARSIM_TYPES_JAR=${MARSIM_TYPES_JAR};MARSIM_JAVA_TEST_DIR=${java_dir}/test;JAVA=${Java_JAVA_EXECUTABLE}"
  TIMEOUT 120 LABELS system)
