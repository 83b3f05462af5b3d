# The atmosphere profile as an LCM message and back.
marsim_library(marsim_atmosphere_lcm atmosphere/lcm SOURCES atmosphere_codec.cc
               DEPENDS PUBLIC marsim_atmosphere marsim_lcmtypes)  # atmosphere_codec.h: Profile <-> atmosphere_model_t
marsim_gtest(codec_test test/codec_test.cc DEPENDS marsim_atmosphere_lcm marsim_atmosphere)
if(TARGET codec_test)
  target_compile_options(codec_test PRIVATE -Wno-maybe-uninitialized)
endif()
