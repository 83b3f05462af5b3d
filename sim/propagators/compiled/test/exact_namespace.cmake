# cmake -DGEN=gen_kernels -DOUT=dir -P exact_namespace.cmake
# The exact build's kernels are the flights' (MARSIM_TSI_EXACT links):
# gen_kernels --exact writes series.h's exact forms in namespace
# marsim::taylor::compiled, whose table (num_kernels, kernel) flight_series
# calls; --exact --reference writes the same kernels in compiled::exact,
# the second set compiled_kernels_test compares (until 2026-12-21 --exact
# alone wrote compiled::exact, and an exact tree did not link).
foreach(mode flights reference)
  set(dir ${OUT}/${mode})
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir})
  set(args --exact)
  set(want "marsim::taylor::compiled")
  if(mode STREQUAL reference)
    list(APPEND args --reference)
    set(want "marsim::taylor::compiled::exact")
  endif()
  execute_process(COMMAND ${GEN} ${dir} 1 ${args} RESULT_VARIABLE rc OUTPUT_QUIET)
  string(REPLACE ";" " " args "${args}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gen_kernels ${dir} 1 ${args}: exit ${rc}")
  endif()
  foreach(file kernels.cc kernels_0.cc)
    file(READ ${dir}/${file} text)
    string(REGEX MATCHALL "\nnamespace marsim[a-z:]*" opened "${text}")
    string(REPLACE "\n" " " opened "${opened}")
    string(STRIP "${opened}" opened)
    if(NOT opened STREQUAL "namespace ${want}")
      message(FATAL_ERROR "gen_kernels ${args}: ${file} opens '${opened}', not namespace ${want}")
    endif()
  endforeach()
  # The exact forms (series.h's detail::, ops.h), none of the fast ones (rec::).
  if(NOT text MATCHES "d::mul\\(" OR text MATCHES "rec::")
    message(FATAL_ERROR "gen_kernels ${args}: kernels_0.cc is not in the exact arithmetic")
  endif()
  message(STATUS "gen_kernels ${args}: namespace ${want}, exact forms")
endforeach()
