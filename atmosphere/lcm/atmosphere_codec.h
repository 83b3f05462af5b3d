// The atmosphere profile as an LCM message and back, exactly (doubles
// travel bit for bit, and the receiver rebuilds the same regions).
#pragma once

#include "atmosphere/profile.h"
#include "marsim/atmosphere_model_t.hpp"

namespace marsim::net {

atmosphere_model_t to_message(const atmosphere::Profile& p);
// Throws std::invalid_argument for a message that is not a valid profile.
atmosphere::Profile from_message(const atmosphere_model_t& m);
// Whether m can be flown: no sections (vacuum, drag off), or sections
// from_message accepts.
bool usable(const atmosphere_model_t& m);

// The same profile (every field but run id and frame): the integrator then
// keeps the one it rebuilt.
bool same_profile(const atmosphere_model_t& a, const atmosphere_model_t& b);

}  // namespace marsim::net
