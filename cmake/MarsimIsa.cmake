# The instruction sets the ISA-dependent code is compiled for, chosen among
# at start-up (sim/isa, docs/tsi.md "Instruction sets").
#
#   MARSIM_ISAS  the ISAs built: "baseline" (the compiler's default flags, the
#                rest of the tree's) and any of x86-64-v3, x86-64-v4 (-march=).
#                Default baseline;x86-64-v3 (x86-64-v4 costs as much again
#                and runs on AVX-512 CPUs only); the sanitizer tree: baseline.
#                "native": only the best level this machine's CPU runs
#                (/proc/cpuinfo's flags at configure time), what
#                scripts/setup.sh --run builds: one set of kernels, not two.
#
# The baseline copy is the libraries themselves. Each other ISA's copy of a
# library's sources (and of its kernels) is compiled with -march=ISA, linked
# into one relocatable object (ld -r) and every symbol it defines renamed
# with a prefix of its own (cmake/MarsimIsaRename.cmake): the inline and
# template functions of the headers it compiled (the model's right-hand
# side, the steppers, std's templates) are weak symbols that the other copy
# also defines, and the linker would keep one arbitrary copy of each for
# both. Only the copy's entry function (marsim_isa_entry_TAG) keeps its
# name; what the copy calls and does not define (non-inline functions of
# other libraries, libstdc++, libm, libquadmath) stays shared.
if(MARSIM_SANITIZE)
  set(marsim_default_isas baseline)
else()
  set(marsim_default_isas "baseline;x86-64-v3")
endif()
set(MARSIM_ISAS "${marsim_default_isas}" CACHE STRING
    "Instruction sets the propagators and Taylor kernels are compiled for, chosen at start-up (baseline, x86-64-v3, x86-64-v4)")
# The best level /proc/cpuinfo's flags (the kernel's reading of CPUID, the
# OS's AVX state included: Linux lists avx only when it saves it) allow;
# baseline without the file.
function(marsim_native_isa var)
  set(best baseline)
  if(EXISTS /proc/cpuinfo)
    file(STRINGS /proc/cpuinfo flags REGEX "^flags" LIMIT_COUNT 1)
    set(v3 TRUE)
    foreach(f avx avx2 fma bmi1 bmi2 f16c movbe abm)  # (Linux lists avx only when the OS saves its state)
      if(NOT flags MATCHES " ${f}( |$)")
        set(v3 FALSE)
      endif()
    endforeach()
    set(v4 ${v3})
    foreach(f avx512f avx512bw avx512cd avx512dq avx512vl)
      if(NOT flags MATCHES " ${f}( |$)")
        set(v4 FALSE)
      endif()
    endforeach()
    if(v4)
      set(best x86-64-v4)
    elseif(v3)
      set(best x86-64-v3)
    endif()
  endif()
  set(${var} ${best} PARENT_SCOPE)
endfunction()
if(MARSIM_ISAS STREQUAL "native")
  marsim_native_isa(marsim_isas_resolved)
  set(MARSIM_ISAS ${marsim_isas_resolved})  # this run's value; the cache keeps "native"
  message(STATUS "MARSIM_ISAS=native: ${MARSIM_ISAS} (this CPU's best)")
endif()
foreach(isa ${MARSIM_ISAS})
  if(NOT isa MATCHES "^(baseline|x86-64-v3|x86-64-v4)$")
    message(FATAL_ERROR "MARSIM_ISAS: '${isa}' is none of baseline, x86-64-v3, x86-64-v4 (or the whole list native)")
  endif()
endforeach()
if(NOT MARSIM_ISAS)
  message(FATAL_ERROR "MARSIM_ISAS is empty: name at least one of baseline, x86-64-v3, x86-64-v4")
endif()
set(MARSIM_ISA_VARIANTS ${MARSIM_ISAS})
list(REMOVE_ITEM MARSIM_ISA_VARIANTS baseline)
if(MARSIM_KERNELS_PREBUILT AND MARSIM_ISA_VARIANTS)
  message(FATAL_ERROR "MARSIM_KERNELS_PREBUILT takes another tree's baseline kernels only: configure with -DMARSIM_ISAS=baseline")
endif()

# marsim_isa_tag(ISA VAR): the ISA as a C identifier (x86-64-v3 -> x86_64_v3).
function(marsim_isa_tag isa var)
  string(REPLACE "-" "_" tag ${isa})
  set(${var} ${tag} PARENT_SCOPE)
endfunction()

# marsim_isa_copy(LIBRARY ISA OBJECTS target ... [ENTRY name]): the renamed
# object of ISA's copy, from the OBJECT libraries listed, added to LIBRARY's
# sources; ENTRY: the symbol that keeps its name (default
# marsim_isa_entry_TAG; sim/ensemble's lane kernels have their own).
function(marsim_isa_copy library isa)
  cmake_parse_arguments(MIC "" "ENTRY" "OBJECTS" ${ARGN})
  marsim_isa_tag(${isa} tag)
  if(NOT MIC_ENTRY)
    set(MIC_ENTRY marsim_isa_entry_${tag})
  endif()
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/isa_${tag})
  set(combined ${dir}/${library}_combined.o)
  set(out ${dir}/${library}_${tag}.o)
  set(objects)
  foreach(t ${MIC_OBJECTS})
    list(APPEND objects $<TARGET_OBJECTS:${t}>)
  endforeach()
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
    COMMAND ${CMAKE_LINKER} -r -o ${combined} ${objects}
    COMMAND ${CMAKE_COMMAND} -DIN=${combined} -DOUT=${out} -DPREFIX=marsim_${tag}.
            -DKEEP=${MIC_ENTRY} -DNM=${CMAKE_NM} -DOBJCOPY=${CMAKE_OBJCOPY}
            -P ${PROJECT_SOURCE_DIR}/cmake/MarsimIsaRename.cmake
    DEPENDS ${objects} ${MIC_OBJECTS} ${PROJECT_SOURCE_DIR}/cmake/MarsimIsaRename.cmake
    COMMAND_EXPAND_LISTS VERBATIM
    COMMENT "The ${isa} copy of ${library}: one object, its symbols renamed")
  set_source_files_properties(${out} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
  target_sources(${library} PRIVATE ${out})
  target_compile_definitions(${library} PRIVATE MARSIM_HAVE_ISA_${tag})
endfunction()
