add_library(marsim_atmosphere table.cc standin.cc fit.cc grid.cc report.cc)
target_include_directories(marsim_atmosphere PUBLIC ${MARSIM_SOURCE_DIR})
target_link_libraries(marsim_atmosphere PUBLIC Eigen3::Eigen)

# The tool and server process (serve needs the scenario reader and LCM).
add_executable(marsim-atmosphere marsim_atmosphere.cc serve.cc)
target_link_libraries(marsim-atmosphere PRIVATE marsim_atmosphere marsim_sim marsim_net)

add_subdirectory(test)
