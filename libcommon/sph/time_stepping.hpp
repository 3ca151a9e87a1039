#pragma once
/// @brief Time integration of the SPH state and the adaptive time step.
///  - Verlet (Monaghan 1989, as DualSPHysics does it): v^{n+1} = v^{n-1} + 2 dt a^n,
///    rho^{n+1} = rho^{n-1} + 2 dt D^n, r^{n+1} = r^n + dt v^n + dt^2/2 a^n; every
///    `correction_every` steps the first-order step v^{n+1} = v^n + dt a^n (likewise rho)
///    decouples the odd and even sequences. One force evaluation per step.
///  - Symplectic position Verlet (Leimkuhler, Reich & Skeel 1996, DualSPHysics' "Symplectic"):
///    half step with the rates at n, rates at n+1/2, then v^{n+1} = v^n + dt a^{n+1/2},
///    r^{n+1} = r^n + dt (v^n + v^{n+1})/2, rho^{n+1} = rho^n (2 - eps)/(2 + eps),
///    eps = -(D/rho)^{n+1/2} dt. Two force evaluations per step, second order.
///  - dt = min(CFL min(dt_f, dt_cv), 0.125 h^2/nu) (Monaghan & Kos 1999): the force criterion
///    dt_f = min_i sqrt(h/|a_i|), the acoustic-viscous dt_cv = min_i h/(c_i + max_j |h v_ij.r_ij/(r^2+eta^2)|),
///    and the viscous diffusion limit for a laminar viscosity nu;
///  - with heat conduction, the thermal limit dt_th = C min_i rho_i c_i h^2/k_i (Cleary &
///    Monaghan 1999's explicit limit; c_i = dH/dT, the apparent heat capacity, so the latent heat
///    of the mushy zone relaxes it), not scaled by the CFL number: C is its own factor.
#include <limits>
#include <string>

namespace solidus::sph {

enum class Integrator { verlet, symplectic };
Integrator integrator_from_string(const std::string& s);  // verlet | symplectic
std::string to_string(Integrator i);

enum class DtCriterion : int { force = 0, acoustic_viscous = 1, viscous = 2, thermal = 3 };
inline constexpr int dt_criterion_count = 4;
std::string to_string(DtCriterion c);

struct DtCriteria {
  double force = std::numeric_limits<double>::infinity();             // s, min sqrt(h/|a|)
  double acoustic_viscous = std::numeric_limits<double>::infinity();  // s
  double viscous = std::numeric_limits<double>::infinity();           // s, 0.125 h^2/nu
  double thermal = std::numeric_limits<double>::infinity();           // s, C rho c h^2/k
};

struct DtChoice {
  double dt = 0.0;
  DtCriterion binding = DtCriterion::acoustic_viscous;
};

/// The step and the criterion that sets it (ties go to the first in the order listed).
DtChoice choose_dt(const DtCriteria& c, double cfl);

}  // namespace solidus::sph
