// Monte Carlo dispersions of a table's density (docs/model.md, Atmosphere):
// rho'(h) = rho(h) exp(scale sigD(h)/100 z(h)), z a zero-mean, unit-variance
// Gaussian process in height with the squared-exponential correlation
// exp(-(h1 - h2)^2 / (2 L^2)), the same at every site of the table (one
// vertical profile of errors). Smooth in h, so the dispersed table is fitted
// by the same piecewise polynomials as the nominal one.
#pragma once

#include <cstdint>
#include <vector>

#include "atmosphere/table.h"

namespace marsim::atmosphere {

struct DensityDispersion {
  double scale = 0.0;           // 0: off; 1: the table's sigD as one standard deviation
  double correlation_km = 10.0; // L: about one density scale height of Mars' lower atmosphere
  std::uint64_t seed = 1;       // the draw: the same seed, the same z(h) on every machine
};

// z at the heights [km]: deterministic in `seed` (std::mt19937_64, whose
// sequence the C++ standard fixes, and Box-Muller), through the
// eigen-decomposition of the correlation matrix (cached per heights and L),
// of which only the eigenpairs it resolves are used (eigenvalues above
// n eps lambda_max; correlation_terms says how many).
std::vector<double> correlated_normal(const std::vector<double>& height_km, double correlation_km,
                                      std::uint64_t seed);
int correlation_terms(const std::vector<double>& height_km, double correlation_km);

// The perturbation of ln rho at every row: scale sigD/100 z (zero when the
// scale is 0). Throws TableError when the table has no sigD column, or for a
// scale or correlation length out of range.
std::vector<double> density_perturbation(const Column& column, const DensityDispersion& d);

// Disperses every row's density: rho exp(density_perturbation). Throws TableError when the table has no
// sigD column, or for a scale or correlation length out of range.
void disperse_density(Column& column, const DensityDispersion& d);

}  // namespace marsim::atmosphere
