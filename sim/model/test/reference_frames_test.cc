// Launch conversion and derived outputs against geometry: a launch state
// derives back to its site, the local basis is orthonormal and the same
// from a position or from angles, and a circular orbit's Kepler elements
// are those of the circle.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/constants/constants.h"
#include "sim/model/local_basis.h"
#include "sim/model/reference_frames.h"

namespace marsim {
namespace {

TEST(LaunchState, DerivesBackToItsSite) {
  const Planet mars;
  for (const LaunchSite site : {LaunchSite{18.4, 77.5, -2.5, 60.0, 75.0, 90.0},
                                LaunchSite{-40.0, -120.0, 1.0, 250.0, 10.0, 200.0},
                                LaunchSite{0.0, 180.0, 0.0, 1.0, 45.0, 0.0}}) {
    const State x = launch_state(site, mars, 1000.0);
    const Derived d = derive(0.0, x, mars, nullptr);
    EXPECT_NEAR(d.latitude_deg, site.latitude_deg, 1e-10);
    EXPECT_NEAR(std::remainder(d.longitude_deg - site.longitude_deg, 360.0), 0.0, 1e-10);
    EXPECT_NEAR(d.altitude_km, site.altitude_km, 1e-9);
    EXPECT_NEAR(d.ground_speed_m_s, site.ground_speed_m_s, 1e-9);
    EXPECT_NEAR(d.flight_path_deg, site.flight_path_deg, 1e-9);
    EXPECT_NEAR(std::remainder(d.heading_deg - site.heading_deg, 360.0), 0.0, 1e-9);
    EXPECT_EQ(x[6], 1000.0);
  }
}

// At rest on the ground the inertial velocity is the planet's rotation:
// Omega (R + h) cos(lat), due east.
TEST(LaunchState, AtRestMovesWithThePlanet) {
  const Planet mars;
  const double lat = 30.0 * kDegToRad, h = 2000.0;
  const State x = launch_state(LaunchSite{30.0, 10.0, h / 1000.0, 0.0, 90.0, 0.0}, mars, 1.0);
  const double speed = std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5]);
  EXPECT_NEAR(speed, mars.omega_rad_s * (mars.radius_m + h) * std::cos(lat), 1e-9);
  const LocalBasis<double> b = local_basis_at(lat, 10.0 * kDegToRad);
  EXPECT_NEAR(dot({x[3], x[4], x[5]}, b.east), speed, 1e-9);
  const Vec3<double> vg = ground_velocity(x, mars);
  EXPECT_NEAR(std::sqrt(dot(vg, vg)), 0.0, 1e-9);
}

TEST(LocalBasis, IsOrthonormalAndTheSameFromPositionOrAngles) {
  const double lat = -0.7, lon = 2.1, r = 3.4e6;
  const LocalBasis<double> a = local_basis_at(lat, lon);
  const Vec3<double> pos = a.up * r;
  const LocalBasis<double> b = local_basis(pos, r);
  for (const auto* v : {&a.north, &a.east, &a.up}) EXPECT_NEAR(dot(*v, *v), 1.0, 1e-15);
  EXPECT_NEAR(dot(a.north, a.east), 0.0, 1e-15);
  EXPECT_NEAR(dot(a.north, a.up), 0.0, 1e-15);
  EXPECT_NEAR(dot(a.east, a.up), 0.0, 1e-15);
  for (int i = 0; i < 3; ++i) {
    const auto& p = i == 0 ? a.north : i == 1 ? a.east : a.up;
    const auto& q = i == 0 ? b.north : i == 1 ? b.east : b.up;
    EXPECT_NEAR(dot(p, q), 1.0, 1e-14) << "vector " << i;
  }
  EXPECT_GT(a.north.z, 0.0);  // north points towards +z
}

// A circular orbit of radius r inclined by i: a = r, e = 0, inclination i,
// periapsis and apoapsis both r - R.
TEST(Kepler, CircularOrbitHasItsElements) {
  const Planet mars;
  const double r = mars.radius_m + 390e3, i = 45.0 * kDegToRad;
  const double v = std::sqrt(mars.mu_m3_s2 / r);
  const State x{r, 0.0, 0.0, 0.0, v * std::cos(i), v * std::sin(i), 1.0};
  const Kepler k = kepler(x, mars);
  EXPECT_NEAR(k.a_m, r, 1e-6);
  EXPECT_NEAR(k.e, 0.0, 1e-12);
  EXPECT_NEAR(k.i_deg, 45.0, 1e-12);
  EXPECT_NEAR(k.periapsis_alt_km, 390.0, 1e-6);
  EXPECT_NEAR(k.apoapsis_alt_km, 390.0, 1e-6);
  EXPECT_NEAR(inclination_deg(x), 45.0, 1e-12);
}

// An ellipse from its periapsis: speed sqrt(mu (2/r_p - 1/a)), e = 1 - r_p / a.
TEST(Kepler, EllipseFromPeriapsis) {
  const Planet mars;
  const double rp = mars.radius_m + 100e3, ra = mars.radius_m + 2000e3, a = 0.5 * (rp + ra);
  const double v = std::sqrt(mars.mu_m3_s2 * (2.0 / rp - 1.0 / a));
  const Kepler k = kepler(State{0.0, rp, 0.0, -v, 0.0, 0.0, 1.0}, mars);
  EXPECT_NEAR(k.a_m, a, 1e-5);
  EXPECT_NEAR(k.e, 1.0 - rp / a, 1e-12);
  EXPECT_NEAR(k.periapsis_alt_km, 100.0, 1e-6);
  EXPECT_NEAR(k.apoapsis_alt_km, 2000.0, 1e-6);
  EXPECT_NEAR(k.true_anomaly_deg, 0.0, 1e-6);
}

}  // namespace
}  // namespace marsim
