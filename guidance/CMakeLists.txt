# The guidance computer (fixed, profile, closed-loop ascent) and flying a
# scenario under it.
marsim_library(marsim_guidance guidance SOURCES ascent.cc cutoff.cc guidance.cc fly.cc
               DEPENDS marsim_flight marsim_scenario marsim_model marsim_rk marsim_text)
if(MARSIM_BUILD_TESTS)
  add_subdirectory(test)
endif()
