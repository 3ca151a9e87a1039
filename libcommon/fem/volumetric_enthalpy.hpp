#pragma once
// Volumetric enthalpy e(T) = ∫ rho(T') dH/dT'(T') dT' [J/m^3], the quantity whose rate the
// heat equation (seed Eq. 11, rho c_p dT/dt) balances, with H(T) the specific enthalpy of the
// chosen model (seed Eqs. 9-10 or tabulated c_p), latent heat included. It is tabulated once on
// a fine temperature grid (the solidus and liquidus are grid points, so the kinks of H fall on
// nodes) by 3-point Gauss-Legendre quadrature per interval, and interpolated linearly between:
// e(T) is then an exact, monotone, invertible function, and the discrete energy sums use it
// both ways, so enthalpy change and heat input balance to round-off.
#include <vector>

#include "materials/material.hpp"

namespace solidus::fem {

class VolumetricEnthalpy {
 public:
  // Table over [t_min, t_max] (K) with spacing about `spacing` (K); linear beyond the ends.
  VolumetricEnthalpy(const materials::Material& material, const materials::EnthalpyRelation& h,
                     double t_min = 150.0, double t_max = 4000.0, double spacing = 0.5);

  double value(double t) const;          // e(T), J/m^3, e(t_min) = 0
  double capacity(double t) const;       // de/dT on the interval holding T, J/(m^3 K)
  double temperature(double e) const;    // inverse of value()
  // Secant slope (e(a) - e(b)) / (a - b), falling back to capacity() when a ~ b.
  double secant(double a, double b) const;

 private:
  std::size_t interval(double t) const;
  std::vector<double> t_, e_;
};

}  // namespace solidus::fem
