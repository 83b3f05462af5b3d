# cmake -DIN=a.o -DOUT=b.o -DPREFIX=p. -DKEEP=entry -DNM=nm -DOBJCOPY=objcopy -P MarsimIsaRename.cmake
# Every symbol IN defines (global, weak, unique and local ones alike, so the
# COMDAT groups' signatures too: the linker merges groups by signature name,
# whatever its binding) gets PREFIX, except KEEP; what IN only references
# keeps its name. cmake/MarsimIsa.cmake says why.
execute_process(COMMAND ${NM} --defined-only ${IN} OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} --defined-only ${IN} failed")
endif()
string(REPLACE "\n" ";" lines "${listing}")
set(symbols "")
foreach(line ${lines})
  if(line MATCHES "^[0-9a-fA-F]* *[A-Za-z] (.+)$" AND NOT CMAKE_MATCH_1 STREQUAL KEEP)
    list(APPEND symbols "${CMAKE_MATCH_1}")
  endif()
endforeach()
list(REMOVE_DUPLICATES symbols)  # local symbols of one name in several sources
set(map "")
foreach(sym ${symbols})
  string(APPEND map "${sym} ${PREFIX}${sym}\n")
endforeach()
get_filename_component(out_dir ${OUT} DIRECTORY)
file(WRITE ${out_dir}/renamed_symbols.txt "${map}")
execute_process(COMMAND ${OBJCOPY} --redefine-syms=${out_dir}/renamed_symbols.txt ${IN} ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OBJCOPY} --redefine-syms failed on ${IN}")
endif()
