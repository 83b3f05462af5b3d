# The atmosphere: Mars-GRAM tables, piecewise-polynomial fits, the stand-in
# spline, grids of columns. Pure: no LCM, no flight.
marsim_library(marsim_atmosphere atmosphere SOURCES table.cc standin.cc fit.cc grid.cc report.cc dispersion.cc
               DEPENDS PUBLIC marsim_constants PRIVATE Eigen3::Eigen)
# PUBLIC constants: grid.h sets its defaults from them; Eigen only in the .cc files.
if(MARSIM_BUILD_TESTS)
  add_subdirectory(test)
endif()
add_subdirectory(lcm)
