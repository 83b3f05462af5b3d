// The array counts a message claims, checked against its size before
// lcm-gen's decoder sizes its vectors by them: the decoder resizes first
// and checks the buffer after, so a random body behind a valid fingerprint
// claiming 2^31 doubles made a process allocate 16 GB and stall.
#pragma once

#include <cstddef>

#include "marsim/atmosphere_model_t.hpp"
#include "marsim/taylor_step_t.hpp"

namespace marsim::lockstep {

// Messages without variable-length arrays: nothing to check.
inline bool counts_fit(const void*, const unsigned char*, std::size_t) { return true; }
// Whether n_coefficients (and n_sections) fit in `size` bytes.
bool counts_fit(const taylor_step_t*, const unsigned char* data, std::size_t size);
bool counts_fit(const atmosphere_model_t*, const unsigned char* data, std::size_t size);

}  // namespace marsim::lockstep
