# The physical constants, header only, below every layer that uses them.
marsim_library(marsim_constants sim/constants INTERFACE)
