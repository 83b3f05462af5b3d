# -DMARSIM_KERNELS_PREBUILT=DIR: this tree links the generated Taylor
# kernels another build tree (DIR, of the same source tree) compiled, and
# neither generates nor compiles its own. .ci/run gives the sanitizer tree
# the normal tree this way: the sanitizer tree compiled the kernels without
# instrumentation anyway (sim/propagators/compiled/CMakeLists.txt says why), so it
# compiled again what the normal tree had compiled already: 12.3 CPU-s a
# kernel file (kernels_2.cc, 8 files), 20.3 and 22.5 s for the two exact
# ones (-O0 under ASan), 12.2 s for gen_kernels.cc, about 150 CPU-s of CI
# (user+sys by /usr/bin/time, the sanitizer tree's own compile commands). The kernels are double arithmetic, held bit for bit
# to series.h's exact arithmetic and to the interpreter by
# compiled_kernels_test, in both trees. DIR must be configured with the
# same MARSIM_TSI_EXACT and with MARSIM_ISAS=baseline, and built first.
set(MARSIM_KERNELS_PREBUILT "" CACHE PATH
    "A build tree of this source whose compiled Taylor kernels this tree links instead of compiling its own (.ci/run: the sanitizer tree takes the normal tree's)")

# marsim_prebuilt_kernels(TARGET GENERATOR DIR FILES): TARGET, the static library
# marsim_kernels would build from DIR's generated files, archived from the
# objects MARSIM_KERNELS_PREBUILT compiled of them. A macro: it sets
# TARGET_sources where marsim_kernels would (the objects; compile options
# set on them do nothing).
macro(marsim_prebuilt_kernels target generator dir files)
  file(RELATIVE_PATH mpk_folder ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  file(RELATIVE_PATH mpk_sub ${CMAKE_CURRENT_BINARY_DIR} ${dir})
  set(mpk_objects_dir ${MARSIM_KERNELS_PREBUILT}/${mpk_folder}/CMakeFiles/${target}.dir/${mpk_sub})
  set(mpk_objects ${mpk_objects_dir}/kernels.cc.o)
  math(EXPR mpk_last "${files} - 1")
  foreach(mpk_i RANGE ${mpk_last})
    list(APPEND mpk_objects ${mpk_objects_dir}/kernels_${mpk_i}.cc.o)
  endforeach()
  foreach(mpk_o ${mpk_objects})
    if(NOT EXISTS ${mpk_o})
      message(FATAL_ERROR "MARSIM_KERNELS_PREBUILT=${MARSIM_KERNELS_PREBUILT}: no ${mpk_o} "
                          "(build that tree first, with the same source and ${files} kernel files)")
    endif()
  endforeach()
  add_library(${target} STATIC ${mpk_objects})
  set_target_properties(${target} PROPERTIES LINKER_LANGUAGE CXX)
  target_link_libraries(${target} PRIVATE marsim_taylor Boost::headers)
  set_target_properties(${generator} PROPERTIES EXCLUDE_FROM_ALL ON)  # nothing to generate here
  set(${target}_sources ${mpk_objects} PARENT_SCOPE)
endmacro()
