add_library(marsim_atmosphere table.cc standin.cc fit.cc grid.cc report.cc)
target_include_directories(marsim_atmosphere PUBLIC ${MARSIM_SOURCE_DIR})
target_link_libraries(marsim_atmosphere PUBLIC Eigen3::Eigen)

add_executable(marsim-atmosphere marsim_atmosphere.cc)
target_link_libraries(marsim-atmosphere PRIVATE marsim_atmosphere)
add_subdirectory(test)
