# One library a folder, and a folder's headers visible only to the targets
# that declare the library as a dependency.
#
#   marsim_library(NAME DIR [INTERFACE] [SOURCES a.cc ...]
#                  [DEPENDS [PUBLIC] lib ... [PRIVATE] lib ...]
#                  [HEADERS_OF [PUBLIC] lib ...])
#
# The library's include root is a folder in the build tree holding one
# symbolic link, DIR -> the source folder DIR, so "DIR/x.h" resolves for the
# library itself and for what declares it, and for nothing else: an
# #include across the layers that CMake was not told of is a compile error,
# not a silent back edge. DEPENDS are PRIVATE unless marked PUBLIC (they
# are target_link_libraries' items, keywords included): PUBLIC only where
# the library's own headers include the other library's headers, so a user
# of the library compiles them; everything else the user must declare
# itself (scripts/include_graph.py checks both). HEADERS_OF puts another
# library's headers on the include path without linking it: for its
# header-only parts (types, inline functions), so a library that needs a
# type does not link what the other library links (the Scenario holds an
# IntegratorSpec, a struct of sim/propagators, and links no propagator).
# An INTERFACE library's DEPENDS are all INTERFACE. docs/architecture.md
# lists the layers.
function(marsim_library name dir)
  cmake_parse_arguments(ML "INTERFACE" "" "SOURCES;DEPENDS;HEADERS_OF" ${ARGN})
  set(stage ${CMAKE_BINARY_DIR}/include/${name})
  get_filename_component(parent ${stage}/${dir} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT IS_SYMLINK ${stage}/${dir})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${dir} ${stage}/${dir} SYMBOLIC)
  endif()
  # Installed, the headers keep the folder layout under include/.
  set(includes $<BUILD_INTERFACE:${stage}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(ML_INTERFACE)
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${includes})
    list(REMOVE_ITEM ML_DEPENDS PUBLIC PRIVATE)
    target_link_libraries(${name} INTERFACE ${ML_DEPENDS})
  else()
    add_library(${name} ${ML_SOURCES})
    target_include_directories(${name} PUBLIC ${includes})
    target_link_libraries(${name} PRIVATE ${ML_DEPENDS})
  endif()
  set(visibility PRIVATE)
  foreach(h ${ML_HEADERS_OF})
    if(h MATCHES "^(PUBLIC|PRIVATE)$")
      set(visibility ${h})
    else()
      if(ML_INTERFACE)
        set(visibility INTERFACE)
      endif()
      # Installed, every library's headers are under include/ already.
      target_include_directories(${name} ${visibility} $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include/${h}>)
    endif()
  endforeach()
  # cmake --install: the library as marsim::<name without marsim_>, its
  # headers (not its tests') at include/DIR (cmake/MarsimInstall.cmake).
  string(REGEX REPLACE "^marsim_" "" export_name ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name})
  install(TARGETS ${name} EXPORT marsimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir}
          FILES_MATCHING PATTERN "*.h" PATTERN "test" EXCLUDE PATTERN "gen" EXCLUDE)
endfunction()

# marsim_gtest(NAME SOURCE DEPENDS lib ...): a GoogleTest executable beside
# the code it tests, with the source tree's path for data files and the
# tests' shared helpers (testing/).
# Nothing when MARSIM_BUILD_TESTS is off.
function(marsim_gtest name source)
  if(NOT MARSIM_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(MT "" "" "DEPENDS;DEFINES" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${MT_DEPENDS} marsim_testing GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}" ${MT_DEFINES})
  marsim_test_build(${name})  # precompiled gtest.h; -O0 in the sanitizer tree (cmake/MarsimTestBuild.cmake)
  # Label "unit": in-process tests, run by both CI builds (tests/CMakeLists.txt).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()
