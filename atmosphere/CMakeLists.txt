# The atmosphere: Mars-GRAM tables, piecewise-polynomial fits, the stand-in
# spline, grids of columns. Pure: no LCM, no flight.
marsim_library(marsim_atmosphere atmosphere SOURCES table.cc standin.cc fit.cc grid.cc report.cc dispersion.cc
               DEPENDS marsim_constants Eigen3::Eigen)
if(MARSIM_BUILD_TESTS)
  add_subdirectory(test)
endif()
add_subdirectory(lcm)
