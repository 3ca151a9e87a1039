#pragma once
/// @brief Tait's equation of state for weakly compressible SPH (seed Eq. 6; Monaghan 1994):
/// p = B [(rho / rho_ref)^gamma - 1], B = c0^2 rho_ref / gamma, gamma = 7. The sound speed is
/// chosen ~10x the fastest flow speed so that density varies by about 1 % (Monaghan 1994).
#include <cmath>

namespace solidus::sph {

struct TaitEos {
  double rho_ref = 1000.0;  // kg/m^3
  double c0 = 30.0;         // m/s, speed of sound at rho_ref
  double gamma = 7.0;

  double b() const { return c0 * c0 * rho_ref / gamma; }  // Pa
  double pressure(double rho) const { return b() * (std::pow(rho / rho_ref, gamma) - 1.0); }
  // c^2 = dp/drho = c0^2 (rho/rho_ref)^(gamma-1).
  double sound_speed(double rho) const {
    return c0 * std::pow(rho / rho_ref, 0.5 * (gamma - 1.0));
  }
  // Inverse of pressure(): the density that gives pressure p.
  double density(double p) const { return rho_ref * std::pow(1.0 + p / b(), 1.0 / gamma); }
};

}  // namespace solidus::sph
