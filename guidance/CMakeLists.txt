# The guidance computer (fixed, profile, closed-loop ascent) and flying a
# scenario under it.
marsim_library(marsim_guidance guidance SOURCES ascent.cc cutoff.cc guidance.cc fly.cc
               DEPENDS PUBLIC marsim_flight marsim_scenario marsim_model PRIVATE marsim_rk marsim_text)
# PUBLIC: guidance.h, fly.h, ascent.h and cutoff.h take the flight's, scenario's and model's types.
if(MARSIM_BUILD_TESTS)
  add_subdirectory(test)
endif()
