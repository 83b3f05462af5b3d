// The structure of a tape, as one number: what a generated kernel assumes
// about the tape it runs (operations, arguments, parameters, derivatives,
// outputs), and nothing about the values of its constants.
#pragma once

#include <cstdint>

#include "sim/taylor/tape.h"

namespace marsim::taylor::compiled {

template <class S>
std::uint64_t tape_signature(const Tape<S>& tape) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  auto mix = [&](std::int64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= static_cast<std::uint64_t>(v >> (8 * i)) & 0xff;
      h *= 1099511628211ull;
    }
  };
  mix(tape.num_vars());
  mix(tape.size());
  mix(tape.num_params());
  for (const auto& nd : tape.nodes()) {
    mix(static_cast<int>(nd.op));
    mix(nd.a);
    mix(nd.b);
  }
  for (int i = 0; i < tape.num_vars(); ++i) mix(tape.deriv(i));
  mix(tape.num_outputs());
  for (int i = 0; i < tape.num_outputs(); ++i) mix(tape.output(i));
  return h;
}

}  // namespace marsim::taylor::compiled
