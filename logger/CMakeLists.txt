add_executable(marsim-logger marsim_logger.cc)
target_link_libraries(marsim-logger PRIVATE marsim_net Boost::program_options)

add_executable(marsim-log marsim_log.cc)
target_link_libraries(marsim-log PRIVATE marsim_net)
