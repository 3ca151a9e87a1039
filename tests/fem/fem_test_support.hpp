#pragma once
// Constant-property materials for the verification problems (no file needed).
#include "materials/material.hpp"

namespace solidus::test {

// rho, c_p, k constant over 150-4000 K; latent heat L released over [ts, tl]; resistivity r.
inline materials::Material constant_material(double rho, double cp, double k, double ts = 3500.0,
                                             double tl = 3600.0, double latent = 0.0, double resistivity = 1e-6) {
  materials::Material m;
  m.name = "constant";
  m.source = "constant_material()";
  m.solidus = ts;
  m.liquidus = tl;
  m.latent_heat = latent;
  m.cp_solid = cp;
  m.cp_liquid = cp;
  const std::vector<double> t{150.0, 4000.0};
  m.conductivity = materials::PiecewiseLinear(t, {k, k});
  m.specific_heat = materials::PiecewiseLinear(t, {cp, cp});
  m.density = materials::PiecewiseLinear(t, {rho, rho});
  m.resistivity = materials::PiecewiseLinear(t, {resistivity, resistivity});
  return m;
}

}  // namespace solidus::test
