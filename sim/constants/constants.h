// Physical constants of the flight model (docs/model.md, Constants), defined
// once, below every layer that uses them (the atmosphere, the model).
// Every value is a default a scenario file may override.
#pragma once

namespace marsim {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

inline constexpr double kMuMars_m3_s2 = 4.282837e13;    // Mars GM
inline constexpr double kRadiusMola_m = 3396.0e3;       // MOLA reference radius
inline constexpr double kOmegaMars_rad_s = 7.088218e-5; // rotation about +z
inline constexpr double kG0_m_s2 = 9.80665;             // standard gravity
inline constexpr double kGammaMarsAir = 1.35;           // ratio of specific heats
inline constexpr double kMolarGas_J_molK = 8.3144598;   // R_a
inline constexpr double kMolarMassMars_kg_mol = 0.04334;// M_a
inline constexpr double kGasConstantMars_J_kgK = kMolarGas_J_molK / kMolarMassMars_kg_mol;  // R_a / M_a
inline constexpr double kAreaMav_m2 = 0.09079;          // 340 mm diameter
inline constexpr double kMuMoon_m3_s2 = 4.902778e12;
inline constexpr double kRadiusMoonSite_m = 1731.1e3;

}  // namespace marsim
