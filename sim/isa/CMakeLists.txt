# Instruction sets: which the propagators are built for (MARSIM_ISAS, the
# root CMakeLists.txt), which this CPU runs, and the choice of one at
# start-up. Pure: no model.
marsim_library(marsim_isa sim/isa SOURCES isa.cc)
string(REPLACE ";" "," marsim_isas_text "${MARSIM_ISAS}")
target_compile_definitions(marsim_isa PRIVATE "MARSIM_ISAS_BUILT=\"${marsim_isas_text}\"")
marsim_gtest(isa_test test/isa_test.cc DEPENDS marsim_isa)
