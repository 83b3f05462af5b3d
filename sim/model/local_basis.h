// The local north-east-up basis, in the frame of the position it is taken
// at (I for the flight model, R or I for the launch site): from a position
// vector, or from latitude and longitude. Undefined on the polar axis.
#pragma once

#include <cmath>

#include "sim/model/vec3.h"

namespace marsim {

template <class S>
struct LocalBasis {
  Vec3<S> north, east, up;
};

// From position r with |r| = r_norm: up = r/|r|, east = z x r normalised,
// north = up x east.
template <class S>
LocalBasis<S> local_basis(const Vec3<S>& r, const S& r_norm) {
  using std::sqrt;
  const S rho_xy = sqrt(r.x * r.x + r.y * r.y);
  LocalBasis<S> b;
  b.up = r / r_norm;
  b.east = Vec3<S>{-r.y / rho_xy, r.x / rho_xy, S(0)};
  b.north = cross(b.up, b.east);
  return b;
}

// At geocentric latitude lat and longitude lon [rad].
inline LocalBasis<double> local_basis_at(double lat_rad, double lon_rad) {
  LocalBasis<double> b;
  b.north = {-std::sin(lat_rad) * std::cos(lon_rad), -std::sin(lat_rad) * std::sin(lon_rad), std::cos(lat_rad)};
  b.east = {-std::sin(lon_rad), std::cos(lon_rad), 0.0};
  b.up = {std::cos(lat_rad) * std::cos(lon_rad), std::cos(lat_rad) * std::sin(lon_rad), std::sin(lat_rad)};
  return b;
}

}  // namespace marsim
