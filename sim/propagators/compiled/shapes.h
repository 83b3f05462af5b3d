// Which tapes get generated kernels, and how a run's tape shape maps to one.
//
// A section's polynomial degrees are part of a tape's structure, and the
// fits choose them per section (1..8 for T, 1..10 for ln rho by default), so
// kernels for every pair would multiply. Instead a kernel is generated for a
// few padded degrees, and a section of lower degree runs it with its
// leading coefficients zero: Horner over zero coefficients gives the same
// numbers, exactly. Padding costs the products of the zero terms, nothing
// for the (8, 10) sections the shipped fits use nearly everywhere.
#pragma once

#include <vector>

#include "sim/propagators/tsi_propagator.h"

namespace marsim::taylor::compiled {

struct FlightShape {
  bool with_drag = false;
  TapeShape tape;
};

// Degree pairs kernels exist for (besides 0, 0 below and above the table).
inline constexpr int kPaddedDegrees[][2] = {{3, 3}, {8, 10}, {12, 12}};

// The kernel shape a run's shape uses (the degrees padded), or false.
inline bool padded_shape(const TapeShape& in, bool with_drag, TapeShape* out) {
  *out = in;
  if (!in.engine_on) out->mode = ThrustMode::kGimbal;  // the same tape either way
  if (!with_drag) {
    out->temperature_degree = out->density_degree = 0;
    out->uses_inv_r = false;
    return true;
  }
  if (in.temperature_degree == 0 && in.density_degree == 0) return true;
  if (in.uses_inv_r) return false;
  for (const auto& d : kPaddedDegrees) {
    if (in.temperature_degree <= d[0] && in.density_degree <= d[1]) {
      out->temperature_degree = d[0];
      out->density_degree = d[1];
      return true;
    }
  }
  return false;
}

// Every shape a kernel is generated for.
inline std::vector<FlightShape> generated_shapes() {
  std::vector<FlightShape> out;
  struct Engine { bool on; ThrustMode mode; bool turning; };
  const Engine engines[] = {{false, ThrustMode::kGimbal, false},
                            {true, ThrustMode::kGimbal, false},
                            {true, ThrustMode::kAttitude, false},
                            {true, ThrustMode::kAttitude, true}};
  for (const Engine& e : engines) {
    TapeShape s;
    s.engine_on = e.on;
    s.mode = e.mode;
    s.turning = e.turning;
    out.push_back({false, s});  // vacuum or drag off
    out.push_back({true, s});   // below the table: constant T and rho
    TapeShape above = s;
    above.uses_inv_r = true;    // above: isothermal, ln rho = c0 + k / r
    out.push_back({true, above});
    for (const auto& d : kPaddedDegrees) {
      TapeShape sec = s;
      sec.temperature_degree = d[0];
      sec.density_degree = d[1];
      out.push_back({true, sec});
    }
  }
  return out;
}

}  // namespace marsim::taylor::compiled
