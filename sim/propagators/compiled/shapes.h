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

#include <cstdint>
#include <string>
#include <vector>

#include "sim/propagators/tsi_propagator.h"

namespace marsim::taylor::compiled {

struct FlightShape {
  bool with_drag = false;
  TapeShape tape;
};

// A flight shape as the opaque id its kernel carries (Kernel::shape): one
// bit each for drag, engine, attitude mode, turning and 1/r, the degrees
// in a byte each.
inline std::uint64_t shape_id(const FlightShape& fs) {
  const TapeShape& s = fs.tape;
  return std::uint64_t(fs.with_drag) | std::uint64_t(s.engine_on) << 1 |
         std::uint64_t(s.mode == ThrustMode::kAttitude) << 2 | std::uint64_t(s.turning) << 3 |
         std::uint64_t(s.uses_inv_r) << 4 | std::uint64_t(s.temperature_degree & 0xff) << 8 |
         std::uint64_t(s.density_degree & 0xff) << 16;
}
inline FlightShape flight_shape(std::uint64_t id) {
  FlightShape fs;
  fs.with_drag = id & 1;
  fs.tape.engine_on = id >> 1 & 1;
  fs.tape.mode = id >> 2 & 1 ? ThrustMode::kAttitude : ThrustMode::kGimbal;
  fs.tape.turning = id >> 3 & 1;
  fs.tape.uses_inv_r = id >> 4 & 1;
  fs.tape.temperature_degree = static_cast<int>(id >> 8 & 0xff);
  fs.tape.density_degree = static_cast<int>(id >> 16 & 0xff);
  return fs;
}
// The shape in words, for the generated code's comments.
inline std::string describe(const FlightShape& fs) {
  const TapeShape& s = fs.tape;
  auto b = [](bool v) { return std::string(v ? "1" : "0"); };
  return "drag " + b(fs.with_drag) + ", engine " + b(s.engine_on) + ", attitude " +
         b(s.mode == ThrustMode::kAttitude) + ", turning " + b(s.turning) + ", degrees " +
         std::to_string(s.temperature_degree) + "/" + std::to_string(s.density_degree) + ", inv_r " +
         b(s.uses_inv_r);
}

// Degree pairs kernels exist for (besides 0, 0 below and above the table).
// Temperature degree 0: the constant-C_D tape beyond the flat tail's knot
// (TsiPropagator), whose temperature is the section's bound, a constant.
inline constexpr int kPaddedDegrees[][2] = {{0, 10}, {3, 3}, {8, 10}, {12, 12}};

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
