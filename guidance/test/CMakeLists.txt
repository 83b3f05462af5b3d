marsim_gtest(guidance_test guidance_test.cc DEPENDS marsim_guidance)
marsim_gtest(cutoff_test cutoff_test.cc DEPENDS marsim_guidance)
