#pragma once
/// @brief Dynamic boundary particles (Crespo, Gomez-Gesteira & Dalrymple 2007): wall particles
/// that solve continuity and the equation of state like the fluid, so a fluid particle that
/// approaches a wall compresses it and is pushed back by its pressure, but whose momentum is
/// not solved: they stay fixed or follow a prescribed motion.
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "sph/particles.hpp"

namespace solidus::sph {

/// r(t) = r_ref + v t + A sin(2 pi f t): a translation plus an oscillation (a moving plate,
/// a piston, a shaken tank).
struct PrescribedMotion {
  std::array<double, 3> velocity{0, 0, 0};   // m/s
  std::array<double, 3> amplitude{0, 0, 0};  // m
  double frequency = 0.0;                    // Hz
  double displacement(int a, double t) const {
    return velocity[a] * t + amplitude[a] * std::sin(2.0 * std::numbers::pi * frequency * t);
  }
  double speed(int a, double t) const {
    const double w = 2.0 * std::numbers::pi * frequency;
    return velocity[a] + amplitude[a] * w * std::cos(w * t);
  }
};

/// Sets position and velocity of every moving boundary particle for time t (evaluated from
/// t, not integrated, so a resumed run moves the walls exactly as an uninterrupted one).
void move_boundaries(ParticleArrays& p, const std::vector<PrescribedMotion>& motions, double t);

/// DualSPHysics' floor on boundary density: a wall particle whose density falls below the
/// reference would pull fluid towards the wall (negative pressure), so it is held at its
/// reference density.
void clamp_boundary_density(ParticleArrays& p);

}  // namespace solidus::sph

namespace solidus::sph {

/// Gives every boundary and fe_coupled particle the volume m/rho of the median fluid
/// particle, at its own density. A seed's fe_coupled particle carries the mass of the FE
/// material around its node (rho times the lumped nodal volume, 100-300 times a lattice
/// particle's on the Gleeble seed); as a dynamic boundary particle its m/rho is the volume it
/// stands for within the kernel, and with the nodal masses the default seed blows up at
/// step 2. The FE coupling of the hybrid stage carries the nodal mass on its own side. No
/// fluid particles: nothing changes.
void give_walls_the_fluid_lattice_volume(ParticleArrays& p);

}  // namespace solidus::sph
