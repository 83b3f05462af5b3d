// The stand-in atmosphere: a natural cubic spline through every `stride`-th
// point of a table column, in T and ln rho. Smooth (C2) and exact at its
// knots; each spline interval is one section of the profile. The
// least-squares fits of the atmosphere server replace it.
#pragma once

#include "atmosphere/profile.h"
#include "atmosphere/table.h"

namespace marsim::atmosphere {

Profile spline_profile(const Column& column, int stride, double mu_m3_s2, double radius_m,
                       double gas_constant_J_kgK, double gamma);

}  // namespace marsim::atmosphere
