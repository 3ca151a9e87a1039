#pragma once
// Constant-property materials for the verification problems (no file needed), and a short
// controlled heating run on a coarse Gleeble cylinder.
#include "fem/heating_simulation.hpp"
#include "materials/material.hpp"
#include "meshing/generators.hpp"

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

// The Gleeble cylinder with tetrahedra of 2.5 mm and its grips.
inline mesh::TetMesh coarse_cylinder() {
  meshing::CylinderSpec spec;
  spec.element_size = 0.0025;
  spec.grips = {{"grip_low", 0.0, 0.040}, {"grip_high", 0.085, 0.040}};
  return meshing::make_cylinder(spec);
}

// A controlled ramp at 50 K/s to 300 degC (5.6 s) with radiation from the free span and one
// grip contact: every part of a step (controller, Joule source, losses) at work.
inline fem::HeatingSettings short_controlled_ramp() {
  fem::HeatingSettings s;
  s.programme = "ramp 50 300";
  s.losses = {{fem::LossKind::radiation, "lateral", 0.85, 293.15}, {fem::LossKind::contact, "grip_low", 5000, 293.15}};
  return s;
}

}  // namespace solidus::test
