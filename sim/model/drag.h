// Drag coefficient C_D(M), piecewise linear in Mach (docs/model.md, Drag).
#pragma once

#include <array>

namespace marsim {

struct DragTable {
  // Knots (M, C_D); constant beyond the last knot.
  static constexpr int kKnots = 6;
  std::array<double, kKnots> mach{0.0, 0.5, 1.0, 1.3, 2.5, 4.0};
  std::array<double, kKnots> cd{0.2, 0.2, 0.4, 0.57, 0.4, 0.3};

  // Segment j covers [mach[j], mach[j+1]); segment kKnots-1 is M >= 4.
  static constexpr int kSegments = kKnots;
  int segment(double m) const {
    for (int j = kKnots - 1; j > 0; --j)
      if (m >= mach[j]) return j;
    return 0;
  }
  double slope(int j) const {
    return j >= kKnots - 1 ? 0.0 : (cd[j + 1] - cd[j]) / (mach[j + 1] - mach[j]);
  }
  // C_D = c0 + c1 M on segment j.
  double c0(int j) const { return cd[j] - slope(j) * mach[j]; }
  double c1(int j) const { return slope(j); }
  double eval(double m) const {
    const int j = segment(m);
    return c0(j) + c1(j) * m;
  }
  // Mach bounds of segment j (lower, upper; upper < 0 means none).
  double lower(int j) const { return mach[j]; }
  double upper(int j) const { return j >= kKnots - 1 ? -1.0 : mach[j + 1]; }
};

}  // namespace marsim
