#pragma once
/// @brief Viscous pair terms.
///  - Monaghan (1992) artificial viscosity Pi_ij, added to the pressure term of the momentum
///    equation (seed Eq. 5): Pi_ij = (-alpha cbar mu + beta mu^2) / rhobar for approaching
///    pairs (v_ij . r_ij < 0), 0 otherwise; mu = h v_ij . r_ij / (r^2 + eta^2), eta^2 = 0.01 h^2.
///    Between a fluid particle and a boundary particle it is multiplied by wall_factor
///    (DualSPHysics' ViscoBoundFactor): at 1 the walls brake the fluid sliding along them as much
///    as fluid brakes fluid, which holds the dam break's column up against its wall (docs/sph.md).
///  - Morris, Fox & Zhu (1997) laminar viscosity for a physical kinematic viscosity nu:
///    dv_i/dt += sum_j m_j (mu_i + mu_j) / (rho_i rho_j) (r_ij . grad_i W) / (r^2 + eta^2) v_ij,
///    with mu = rho nu per particle (solidification makes nu vary across the mushy zone).
namespace solidus::sph {

struct ArtificialViscosity {
  float alpha = 0.1f, beta = 0.0f;
  float wall_factor = 1.0f;  // Pi_ij multiplier for fluid-boundary pairs
  /// mu_ij, zero for separating pairs. `vr` = v_ij . r_ij, `h_over_r2eta2` = h / (r^2 + eta^2).
  /// `V`: float or a simd.hpp vector.
  template <class V>
  [[gnu::always_inline]] static V mu(V vr, V h_over_r2eta2) { return (vr < 0.0f ? vr : V{}) * h_over_r2eta2; }
  template <class V>
  [[gnu::always_inline]] V pi(V mu_ij, V c_bar, V rho_bar) const {
    return (-alpha * c_bar * mu_ij + beta * mu_ij * mu_ij) / rho_bar;
  }
};

struct MorrisViscosity {
  float nu = 0.0f;  // m^2/s, the run's value (the pair loop reads each particle's, PairView::nu)
  /// The scalar that multiplies v_ij: m_j (mu_i + mu_j)/(rho_i rho_j) F r^2 / (r^2 + eta^2),
  /// with grad_i W = F r_ij (so r_ij . grad_i W = F r^2 <= 0: the term damps v_ij).
  template <class V>
  [[gnu::always_inline]] static V factor(V m_j, float rho_i, float mu_i, V rho_j, V mu_j, V f_r2_over_r2eta2) {
    return m_j * (mu_i + mu_j) / (rho_i * rho_j) * f_r2_over_r2eta2;
  }
};

}  // namespace solidus::sph
