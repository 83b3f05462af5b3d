add_library(marsim_guidance ascent.cc guidance.cc)
target_include_directories(marsim_guidance PUBLIC ${MARSIM_SOURCE_DIR})
target_link_libraries(marsim_guidance PUBLIC marsim_sim)

add_executable(marsim-guidance marsim_guidance.cc)
target_link_libraries(marsim-guidance PRIVATE marsim_guidance marsim_net_sim)

add_subdirectory(test)
