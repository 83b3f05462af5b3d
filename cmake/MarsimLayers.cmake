# One library a folder, and a folder's headers visible only to the targets
# that declare the library as a dependency.
#
#   marsim_library(NAME DIR [INTERFACE] [SOURCES a.cc ...] [DEPENDS lib ...])
#
# The library's include root is a folder in the build tree holding one
# symbolic link, DIR -> the source folder DIR, so "DIR/x.h" resolves for the
# library itself and for whatever links it (DEPENDS are PUBLIC), and for
# nothing else: an #include across the layers that CMake was not told of is
# a compile error, not a silent back edge. docs/architecture.md lists the
# layers.
function(marsim_library name dir)
  cmake_parse_arguments(ML "INTERFACE" "" "SOURCES;DEPENDS" ${ARGN})
  set(stage ${CMAKE_BINARY_DIR}/include/${name})
  get_filename_component(parent ${stage}/${dir} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT IS_SYMLINK ${stage}/${dir})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${dir} ${stage}/${dir} SYMBOLIC)
  endif()
  if(ML_INTERFACE)
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${stage})
    target_link_libraries(${name} INTERFACE ${ML_DEPENDS})
  else()
    add_library(${name} ${ML_SOURCES})
    target_include_directories(${name} PUBLIC ${stage})
    target_link_libraries(${name} PUBLIC ${ML_DEPENDS})
  endif()
endfunction()

# marsim_gtest(NAME SOURCE DEPENDS lib ...): a GoogleTest executable beside
# the code it tests, with the source tree's path for data files.
function(marsim_gtest name source)
  cmake_parse_arguments(MT "" "" "DEPENDS;DEFINES" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${MT_DEPENDS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MARSIM_SOURCE_DIR="${MARSIM_SOURCE_DIR}" ${MT_DEFINES})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
