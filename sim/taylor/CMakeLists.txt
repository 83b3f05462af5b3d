# The Taylor engine: recording a right-hand side as a tape, the recurrences,
# step control. Generic: knows no model.
marsim_library(marsim_taylor sim/taylor INTERFACE)
marsim_gtest(recurrences_test test/recurrences_test.cc DEPENDS marsim_taylor)
