# The atmosphere: Mars-GRAM tables, piecewise-polynomial fits, the stand-in
# spline, grids of columns. Pure: no LCM, no flight.
marsim_library(marsim_atmosphere atmosphere SOURCES table.cc standin.cc fit.cc grid.cc report.cc dispersion.cc dispersion_fit.cc
               DEPENDS PUBLIC marsim_constants PRIVATE marsim_text Eigen3::Eigen)
# PUBLIC constants: grid.h sets its defaults from them; Eigen and the text only in the .cc files.
target_link_libraries(marsim_atmosphere PRIVATE nlohmann_json::nlohmann_json)  # report.cc only
if(MARSIM_BUILD_TESTS)
  add_subdirectory(test)
endif()
add_subdirectory(lcm)
