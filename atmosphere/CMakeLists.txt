add_library(marsim_atmosphere table.cc standin.cc)
target_include_directories(marsim_atmosphere PUBLIC ${MARSIM_SOURCE_DIR})
