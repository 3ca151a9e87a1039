#pragma once
/// @brief Solidification of the moving particles (heat and flow on): what a particle's phase does
/// to its flow, seed §2.3 ("solid particles as a very viscous pseudo-fluid") with three choices
/// of ours, each a small function here and each an option of solidus-sph (docs/sph.md):
///  - viscosity through the mushy zone, log-linear in the solid fraction f_s:
///      nu = nu_l (nu_s / nu_l)^f_s,
///    from the liquid's nu_l = mu(T)/rho (the material's mu column at T >= T_l, or a given value)
///    to the solid value nu_s. By default nu_s is the largest viscosity whose explicit limit
///    0.125 h^2/nu does not bind the step below the acoustic one (h c0 / (8 CFL)): 1e4-1e6 times
///    the liquid's at the seed's resolutions, and free of cost;
///  - particles at or above a solid fraction (default 1: fully solid) are rigid: held where they
///    are at zero velocity, out of the momentum solve, exchanging heat and acting on the flow as
///    a wall of their own material (a dynamic boundary particle), until they melt again;
///  - shrinkage: the equation of state's reference density follows the material's rho(T) down
///    to the solidus (rho(T_s) below: a rigid solid does not contract further, and its thermal
///    contraction makes no porosity), so freezing steel contracts and the liquid moves to feed
///    it. The pressure is held at or above a cavitation pressure (gauge; default -1 atm, the
///    absolute zero of a melt under one atmosphere without dissolved gas): where shrinkage cannot
///    be fed the liquid stops being pulled and the volume it lacks is void. A particle whose
///    density lies below the one that gives the cavitation pressure holds the void fraction
///    1 - rho/rho_ref of its volume: unfed shrinkage, the feeding model of casting codes
///    (Pequet, Gremaud & Rappaz, Metall. Mater. Trans. A 33 (2002) 2095), at the particle scale.
#include <vector>

#include "materials/material.hpp"
#include "sph/eos.hpp"

namespace solidus::sph {

struct PhaseChangeSettings {
  bool on = false;
  double liquid_viscosity = 0.0;  // m^2/s; 0: the material's mu(max(T, T_l)) / rho_ref
  double solid_viscosity = 0.0;   // m^2/s, > 0 (the stage fills in its default)
  double rigid_solid_fraction = 1.0;  // [1], in (0, 1]
  bool shrinkage = true;
  double cavitation_pressure = -101325.0;  // Pa (gauge)
};

/// f_s = 1 - f_l(T), the material's linear release over [T_s, T_l] (seed Eqs. 9-10).
double solid_fraction(const materials::Material& m, double t);

/// nu_l (nu_s / nu_l)^f_s.
double mushy_viscosity(double nu_liquid, double nu_solid, double solid_fraction);

/// The liquid's kinematic viscosity at T (the given value, or the material's mu at max(T, T_l)
/// over rho); InputError when neither is there.
double liquid_viscosity(const materials::Material& m, const PhaseChangeSettings& s, double t, double rho_ref);

/// rho(max(T, T_s)) of the material.
double phase_reference_density(const materials::Material& m, double t);

/// The density at which the Tait pressure of `eos` (its rho_ref the particle's) equals p_cav;
/// 0 when p_cav <= -B (the equation of state never reaches it).
double cavitation_density(const TaitEos& eos, double cavitation_pressure);

/// The void fraction of a particle: 1 - rho/rho_ref where rho < the cavitation density, else 0.
double void_fraction(double rho, double rho_ref, double cavitation_density);

}  // namespace solidus::sph
