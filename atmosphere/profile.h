// The atmosphere as integrators see it: a vertical profile made of sections,
// each a polynomial for T(h) and one for ln rho(h) in a scaled altitude, plus
// the isothermal hydrostatic extension above the top and constant values
// below the bottom (docs/model.md, Atmosphere). A Taylor integrator expands these
// polynomials exactly and ends its steps at the section bounds; Runge-Kutta
// methods evaluate them pointwise. Builders: the stand-in spline (standin.h)
// and the least-squares fits of the atmosphere server.
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace marsim::atmosphere {

inline constexpr int kMaxDegree = 12;

// p(h) = sum_k c[k] s^k, s = (h - mid_m) inv_half, for k <= degree; the
// coefficient type C is double, or the Taylor recording scalar when the
// coefficients are tape parameters.
template <class C>
struct PolyT {
  C mid_m = C(0);
  C inv_half = C(1);
  std::array<C, kMaxDegree + 1> c{};
  int degree = 0;

  template <class X>
  X eval(const X& h_m) const {
    X p = X(c[degree]);
    if (degree == 0) return p;
    const X s = (h_m - X(mid_m)) * X(inv_half);
    for (int k = degree - 1; k >= 0; --k) p = p * s + X(c[k]);
    return p;
  }
};

// One region of the profile: a section, the constant region below the
// bottom, or the isothermal extension above the top, where
// ln rho = c0 + inv_r / r.
template <class C>
struct RegionT {
  PolyT<C> temperature_K;
  PolyT<C> ln_density;
  C inv_r = C(0);
  bool uses_inv_r = false;

  // Temperature [K] and density [kg/m^3] at altitude h [m], radius r [m].
  template <class X>
  void eval(const X& h_m, const X& r_m, X& temperature_K_out, X& density_kg_m3) const {
    using std::exp;
    temperature_K_out = temperature_K.eval(h_m);
    X ln_rho = ln_density.eval(h_m);
    if (uses_inv_r) ln_rho = ln_rho + X(inv_r) / r_m;
    density_kg_m3 = exp(ln_rho);
  }
};
using Region = RegionT<double>;

// p(h) = sum_k c[k] s^k with s = (h - mid_m) / half_m.
struct ScaledPoly {
  double mid_m = 0.0;
  double half_m = 1.0;
  std::vector<double> c;

  double eval(double h_m) const {
    const double s = (h_m - mid_m) / half_m;
    double p = c.back();
    for (int k = static_cast<int>(c.size()) - 2; k >= 0; --k) p = p * s + c[k];
    return p;
  }
  double derivative(double h_m) const {
    const double s = (h_m - mid_m) / half_m;
    double p = 0.0;
    for (int k = static_cast<int>(c.size()) - 1; k >= 1; --k) p = p * s + k * c[k];
    return p / half_m;
  }
  PolyT<double> poly() const {
    if (c.empty() || c.size() > kMaxDegree + 1)
      throw std::invalid_argument("ScaledPoly: degree must be 0.." + std::to_string(kMaxDegree));
    PolyT<double> p;
    p.mid_m = mid_m;
    p.inv_half = 1.0 / half_m;
    p.degree = static_cast<int>(c.size()) - 1;
    for (size_t k = 0; k < c.size(); ++k) p.c[k] = c[k];
    return p;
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

  // Builds the regions from the sections; call after filling them.
  void finalize() {
    if (sections.empty()) throw std::invalid_argument("Profile: no sections");
    regions_.clear();
    Region below;
    below.temperature_K.c[0] = sections.front().temperature_K.eval(bottom_m());
    below.ln_density.c[0] = sections.front().ln_density.eval(bottom_m());
    regions_.push_back(below);
    for (const auto& sec : sections) {
      Region r;
      r.temperature_K = sec.temperature_K.poly();
      r.ln_density = sec.ln_density.poly();
      regions_.push_back(r);
    }
    // rho = rho_top exp(-mu/(R* T_top) (1/r_top - 1/r))
    Region above;
    const double t_top = sections.back().temperature_K.eval(top_m());
    const double k = mu_m3_s2 / (gas_constant_J_kgK * t_top);
    above.temperature_K.c[0] = t_top;
    above.ln_density.c[0] = sections.back().ln_density.eval(top_m()) - k / (radius_m + top_m());
    above.inv_r = k;
    above.uses_inv_r = true;
    regions_.push_back(above);
  }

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
  // Bounds of region i.
  double lower(int i) const { return i <= -1 ? -HUGE_VAL : i >= num_sections() ? top_m() : sections[i].h_lo_m; }
  double upper(int i) const { return i <= -1 ? bottom_m() : i >= num_sections() ? HUGE_VAL : sections[i].h_hi_m; }

  const Region& region(int i) const { return regions_.at(i + 1); }

  // Temperature [K] and density [kg/m^3] at altitude h [m].
  void eval(double h_m, double& temperature_K, double& density_kg_m3) const {
    region(index(h_m)).eval(h_m, h_m + radius_m, temperature_K, density_kg_m3);
  }

 private:
  std::vector<Region> regions_;  // below, sections..., above
};

}  // namespace marsim::atmosphere
