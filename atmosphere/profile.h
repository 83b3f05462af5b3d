// The atmosphere as integrators see it: a vertical profile made of sections,
// each a polynomial for T(h) and one for ln rho(h) in a scaled altitude, plus
// the isothermal hydrostatic extension above the top and constant values
// below the bottom (model.md, Atmosphere). A Taylor integrator expands these
// polynomials exactly and ends its steps at the section bounds; Runge-Kutta
// methods evaluate them pointwise. Builders: the stand-in spline (standin.h)
// and the least-squares fits of the atmosphere server.
#pragma once

#include <cmath>
#include <vector>

namespace marsim::atmosphere {

// p(h) = sum_k c[k] s^k with s = (h - mid_m) / half_m.
struct ScaledPoly {
  double mid_m = 0.0;
  double half_m = 1.0;
  std::vector<double> c;

  template <class S>
  S eval(const S& h_m) const {
    const S s = (h_m - S(mid_m)) * S(1.0 / half_m);
    S p = S(c.back());
    for (int k = static_cast<int>(c.size()) - 2; k >= 0; --k) p = p * s + S(c[k]);
    return p;
  }
  double derivative(double h_m) const {
    const double s = (h_m - mid_m) / half_m;
    double p = 0.0;
    for (int k = static_cast<int>(c.size()) - 1; k >= 1; --k) p = p * s + k * c[k];
    return p / half_m;
  }
};

struct Section {
  double h_lo_m = 0.0;  // valid on [h_lo_m, h_hi_m)
  double h_hi_m = 0.0;
  ScaledPoly temperature_K;
  ScaledPoly ln_density;  // ln(rho / (1 kg/m^3))
};

struct Profile {
  std::vector<Section> sections;  // contiguous, increasing altitude
  double mu_m3_s2 = 0.0;          // for the hydrostatic extension
  double radius_m = 0.0;          // reference radius: r = radius_m + h
  double gas_constant_J_kgK = 0.0;  // R* = R_a / M_a
  double gamma = 0.0;               // ratio of specific heats

  int num_sections() const { return static_cast<int>(sections.size()); }
  double bottom_m() const { return sections.front().h_lo_m; }
  double top_m() const { return sections.back().h_hi_m; }

  // -1 below the bottom, num_sections() above the top, else the section.
  int index(double h_m) const {
    if (h_m < bottom_m()) return -1;
    if (h_m >= top_m()) return num_sections();
    int lo = 0, hi = num_sections() - 1;
    while (lo < hi) {
      int mid = (lo + hi + 1) / 2;
      if (sections[mid].h_lo_m <= h_m) lo = mid; else hi = mid - 1;
    }
    return lo;
  }
  // Bounds of region i (lower < -inf marker: none).
  double lower(int i) const { return i <= -1 ? -HUGE_VAL : i >= num_sections() ? top_m() : sections[i].h_lo_m; }
  double upper(int i) const { return i <= -1 ? bottom_m() : i >= num_sections() ? HUGE_VAL : sections[i].h_hi_m; }

  double top_temperature_K() const { return sections.back().temperature_K.eval(top_m()); }
  double top_ln_density() const { return sections.back().ln_density.eval(top_m()); }
  double bottom_temperature_K() const { return sections.front().temperature_K.eval(bottom_m()); }
  double bottom_ln_density() const { return sections.front().ln_density.eval(bottom_m()); }

  // Temperature [K] and density [kg/m^3] in region i at altitude h [m].
  template <class S>
  void eval(int i, const S& h_m, S& temperature_K, S& density_kg_m3) const {
    using std::exp;
    if (i < 0) {
      temperature_K = S(bottom_temperature_K());
      density_kg_m3 = S(std::exp(bottom_ln_density()));
    } else if (i >= num_sections()) {
      // rho = rho_top exp(-mu/(R* T_top) (1/r_top - 1/r))
      const double t_top = top_temperature_K();
      const double r_top = radius_m + top_m();
      const double k = mu_m3_s2 / (gas_constant_J_kgK * t_top);
      temperature_K = S(t_top);
      density_kg_m3 = exp(S(top_ln_density() - k / r_top) + S(k) / (h_m + S(radius_m)));
    } else {
      const Section& sec = sections[i];
      temperature_K = sec.temperature_K.eval(h_m);
      density_kg_m3 = exp(sec.ln_density.eval(h_m));
    }
  }
  void eval(double h_m, double& temperature_K, double& density_kg_m3) const {
    eval<double>(index(h_m), h_m, temperature_K, density_kg_m3);
  }
};

}  // namespace marsim::atmosphere
