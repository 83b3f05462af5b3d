add_executable(marsim-guidance marsim_guidance.cc)
target_link_libraries(marsim-guidance PRIVATE marsim_net_sim)
